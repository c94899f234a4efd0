#pragma once
// eps-sampling of the limit surface (seed ch. 3.4) and its triangulation (ch. 3.5): each
// patch's (u, v) domain is split 1-to-4 until every sub-patch passes the criterion: the
// seed's (an enclosing ball B(c, r) with lfs(c) > 3 r / eps, Eq. 3.13) or the tight one
// (sup over the sub-patch of d(p, corners) - eps lfs(p) < 0, certified; docs/EPS_CRITERION.md).
// The samples are triangulated per patch by a constrained Delaunay triangulation with the
// shared control edges as constraints.
#include "medialoop/base/Errors.h"
#include "medialoop/medial/LfsOracle.h"
#include "medialoop/sampling/CoveringRadius.h"
#include "medialoop/surface/PatchSampleGrid.h"

#include <string>

namespace medialoop {

// When a sub-patch needs no further split (docs/EPS_CRITERION.md).
enum class EpsCriterion { Seed, Tight };
const char* toString(EpsCriterion c);                      // "seed", "tight"
EpsCriterion parseEpsCriterion(const std::string& name);  // throws InputError

struct EpsSamplingOptions {
    double eps = 0.5;
    EpsCriterion criterion = EpsCriterion::Tight;
    CertifiedMaxOptions cover;  // the tight criterion's certified maximisation
    int tolExp = 6;        // tau_mesh = D 10^-m for discarding degenerate sub-triangles
    int centreLevel = 8;   // sampling of a sub-patch for its enclosing-ball centre
    int maxDepth = 20;     // hard stop against sharp features (counted, not silent)
    // delta: around a singular extraordinary vertex (valence 3 or >= 7) lfs -> 0 and no finite
    // sampling satisfies Eq. (3.13) there. A failing sub-patch whose enclosing ball lies within
    // delta of such a vertex's limit point is left unproven (counted) instead of split, so the
    // result is an eps-sample outside the disks of radius delta around them. 0: 1000 tau_mesh.
    double singularRadius = 0;
    // Sub-triangles the whole sampling may test (0: no limit). Where lfs comes near 0 on a
    // curve (a baseline's medial axis that cuts the surface) the recursion would run to
    // maxDepth along it, 4^20 sub-triangles per patch: past the limit it stops with
    // EpsSamplingTooLarge instead of running for hours (epsSubTriangleBudget, EpsSizeEstimate.h).
    long maxSubTriangles = 0;
};

// Thrown by computeEpsSampling when OPTIONS.maxSubTriangles is exceeded.
struct EpsSamplingTooLarge : InputError {
    explicit EpsSamplingTooLarge(long limit);
    long limit;
};

struct EpsSample {
    int patch = 0;  // the patch that evaluates it (lowest index containing it)
    double u = 0, v = 0;
    Vec3 p = Vec3::Zero();
    int depth = 0;  // recursion depth at which it was introduced (control vertices: 0)
    double lfs = 0;
};

struct EpsSampling {
    double eps = 0;
    std::vector<EpsSample> samples;  // each surface point once (shared edges and corners too)
    std::vector<Tri> triangles;      // closed, oriented like the control mesh
    int maxDepth = 0;
    long subTriangles = 0;           // sub-triangles tested (by either criterion)
    long discarded = 0;              // sub-triangles thinner than tau_mesh
    long depthCapped = 0;            // sub-triangles still failing at maxDepth
    EpsCriterion criterion = EpsCriterion::Tight;  // the one it was computed with
    double singularRadius = 0;       // delta actually used (absolute)
    int singularVertices = 0;        // singular extraordinary vertices (delta-disks)
    long unproven = 0;               // sub-triangles within delta of one, left failing the criterion
    TriMesh mesh() const;
};

// delta = OPTIONS.singularRadius, or its default 1000 tau_mesh.
double singularRadius(const EpsSamplingOptions& options, double diameter);

// The limit points of patch PATCH's corners that are singular extraordinary vertices (the
// centres of its delta-disks).
std::vector<Vec3> singularCornerPoints(const LimitSurface& surface, int patch);

EpsSampling computeEpsSampling(const LimitSurface& surface, const LfsOracle& lfs,
                               const EpsSamplingOptions& options, const ProgressCallback& progress = {},
                               const CancelToken* cancel = nullptr);

}  // namespace medialoop
