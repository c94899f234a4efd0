#pragma once
// Which extraordinary vertices (EVs) of a Loop control mesh have bounded curvature, from the
// eigenstructure of Loop's local subdivision matrix (Stam 1998; seed ch. 5.3, 7.2.1).
//
// Near an EV of valence n the limit surface is, in the characteristic map's coordinates, a
// height function whose leading terms scale with the subdivision eigenvalues: lambda1 (the
// subdominant pair, the tangent plane) and nu, the largest eigenvalue below it (the quadratic
// part). Curvature stays bounded iff nu <= lambda1^2. With Loop's weights:
//   lambda1 = 3/8 + cos(2 pi / n) / 4           (Fourier mode j = 1)
//   mu      = 3/8 + cos(4 pi / n) / 4           (j = 2, the cos 2theta saddle)
//   nu      = max(mu, 1/8)                      (1/8: the outer eigenvalue of the (N+6) matrix)
// mu > lambda1^2 for n >= 7; for n = 3, mu = lambda1 and 1/8 > lambda1^2 = 1/16. The height
// grows like rho^alpha with alpha = log nu / log lambda1: alpha < 2 means curvature ~ rho^(alpha-2)
// is unbounded, the maximal tangent balls shrink to radius 0 and lfs(EV) = 0.
#include "medialoop/base/TriMesh.h"

#include <vector>

namespace medialoop {

struct LoopEigenstructure {
    int valence = 6;
    double lambda1 = 0.5;  // subdominant eigenvalue
    double mu = 0.25;      // second Fourier mode
    double nu = 0.25;      // largest eigenvalue below lambda1
    double alpha = 2;      // height ~ rho^alpha
    bool boundedCurvature = true;
};

LoopEigenstructure loopEigenstructure(int valence);

struct ExtraordinaryVertex {
    int vertex = -1;
    LoopEigenstructure eigen;
    bool singular() const { return !eigen.boundedCurvature; }
};

// Every vertex of valence != 6, in vertex order.
std::vector<ExtraordinaryVertex> extraordinaryVertices(const TriMesh& mesh);

}  // namespace medialoop
