#pragma once
// The extraordinary-vertex study (issue 9, section 3): maximal-ball radii and lfs at foot
// points on rays toward every extraordinary vertex (EV), at parameter distances rho = 2^-k,
// and the log-log slope of radius against rho next to the slope Loop's eigenstructure
// predicts (mesh/ExtraordinaryVertices.h). Plain data in and out; the radii come from the
// project's own sphere search (MedialSpheres.h) on a foot "tessellation" made of the ray
// samples, lfs from an LfsOracle the caller built (the pipeline's MA at some level).
//
// A ray: in the lowest-index control face incident to the EV, from the EV's corner of the
// parameter triangle T along the bisector of T's angle there; rho is the Euclidean distance
// in that patch's (u, v) from the corner. rho = 2^-k is subdivision depth k: the corner's
// sub-triangle after k Loop steps has parameter size 2^-k.
#include "medialoop/medial/LfsOracle.h"
#include "medialoop/medial/MedialSpheres.h"
#include "medialoop/mesh/ExtraordinaryVertices.h"

#include <string>
#include <vector>

namespace medialoop {

class PatchBvh;

// At most MAX_EVS of the mesh's EVs (0: all), in vertex order: the first EV of every valence
// present, then an evenly strided spread over the rest. Deterministic.
std::vector<ExtraordinaryVertex> selectStudyVertices(const TriMesh& mesh, int maxEvs);

struct EvRay {
    int vertex = -1;
    LoopEigenstructure eigen;
    int patch = -1;           // lowest-index face incident to the vertex
    int corner = 0;           // the vertex's corner of that face (0, 1, 2)
    Vec2 origin, direction;   // corner of T and the unit bisector, in (u, v)
    Vec2 at(double rho) const { return origin + rho * direction; }
};

std::vector<EvRay> evRays(const TriMesh& control, const std::vector<ExtraordinaryVertex>& evs);

struct EvStudyOptions {
    int finestExp = 20;        // rho = 2^-1 ... 2^-finestExp
    int fitOctaves = 10;       // the fit uses rho in [2^-finestExp, 2^-(finestExp - fitOctaves)]
    MedialSphereOptions spheres;
};

// rho_k = 2^-k, k = 1 .. finestExp.
std::vector<double> studyRhos(const EvStudyOptions& o);

// One ray on one surface: radius and lfs per rho, in units of D (the control mesh's
// bounding-box diagonal, LimitSurface::diameter()). Unbounded spheres have radius +inf.
struct EvCurve {
    int vertex = -1;
    LoopEigenstructure eigen;
    std::vector<double> rho;
    std::vector<double> inner, outer, lfs;
    std::vector<SphereStatus> innerStatus, outerStatus;
};

// Grows both maximal spheres at every ray sample (computeMedialSpheres over the samples) and
// queries LFS there (may be null: lfs NaN). Parallel inside, deterministic.
std::vector<EvCurve> studyRays(const LimitSurface& surface, const PatchBvh& bvh, const LfsOracle* lfs,
                               const std::vector<EvRay>& rays, const EvStudyOptions& options,
                               const CancelToken* cancel = nullptr);

struct LogLogFit {
    double exponent = 0;  // NaN if fewer than 3 usable points
    int points = 0;
    double rhoMin = 0, rhoMax = 0;  // the rho range actually used
};

// Least-squares slope of log radius against log rho over the points with rho in
// [rhoLo, rhoHi] whose radius is finite and positive (unbounded spheres are +inf).
LogLogFit fitLogLog(const std::vector<double>& rho, const std::vector<double>& radius, double rhoLo, double rhoHi);

// The exponent eigen-analysis predicts for the radius over rho in [rhoLo, rhoHi]: curvature
// grows like (nu / lambda1^2)^k at depth k = -log2 rho, so the radius is bounded by
// ~ rho^log2(nu / lambda1^2) at a singular EV, 0 (bounded) otherwise. APPROX_LEVEL > 0 is
// Bfr with that smooth approximation level: below rho = 2^-a the Gregory cap has bounded
// curvature, so 0 when the whole range lies there.
double theoryExponent(const LoopEigenstructure& e, int approxLevel, double rhoLo, double rhoHi);

// "exact" or "bfr:a" (a in the Bfr approximation range); throws InputError otherwise.
struct EvEvaluator {
    LimitSurface::Evaluator evaluator = LimitSurface::Evaluator::Exact;
    int approxLevel = 0;  // Bfr only
    std::string name() const;
};
EvEvaluator parseEvEvaluator(const std::string& text);

}  // namespace medialoop
