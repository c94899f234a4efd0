#include "medialoop/mesh/ExtraordinaryVertices.h"

#include <algorithm>
#include <cmath>

namespace medialoop {

LoopEigenstructure loopEigenstructure(int n) {
    const double pi = std::acos(-1.0);
    LoopEigenstructure e;
    e.valence = n;
    e.lambda1 = 3.0 / 8.0 + std::cos(2 * pi / n) / 4;
    e.mu = 3.0 / 8.0 + std::cos(4 * pi / n) / 4;
    // For n = 3 the j = 2 mode is the j = 1 mode again (cos(4pi/3) = cos(2pi/3)): it is lambda1
    // itself, so only the outer eigenvalue 1/8 lies below lambda1.
    const bool muIsLambda1 = std::abs(e.mu - e.lambda1) < 1e-15;
    e.nu = muIsLambda1 ? 1.0 / 8.0 : std::max(e.mu, 1.0 / 8.0);
    e.alpha = std::log(e.nu) / std::log(e.lambda1);
    // Regular (n = 6): nu = lambda1^2 exactly; round-off must not call it singular.
    e.boundedCurvature = e.nu <= e.lambda1 * e.lambda1 * (1 + 1e-12);
    return e;
}

std::vector<ExtraordinaryVertex> extraordinaryVertices(const TriMesh& mesh) {
    std::vector<ExtraordinaryVertex> out;
    const std::vector<int> valence = vertexValences(mesh);
    for (int v = 0; v < int(valence.size()); ++v)
        if (valence[v] != 6 && valence[v] > 0) out.push_back({v, loopEigenstructure(valence[v])});
    return out;
}

}  // namespace medialoop
