#pragma once
// lfs-aware Delaunay remeshing of the limit surface (seed ch. 6.2): CGAL's Mesh_3 restricted-
// Delaunay surface meshing of a fine tessellation of the limit surface, with the facet-size
// field  scale * lfs  and a lower bound on the facets' angles, then every vertex moved onto
// the limit surface by the project's closest point (PatchBvh).
//
// Why the result is an eps-sample: a certificate, not the size field. Each round meshes with
// the facet size s lfs (s = 0.8 eps by default: on the bundled meshes the largest measured
// d(p, Q) / lfs(p) of such a mesh is about s), then certifyEpsSample proves d(p, Q) < eps lfs(p)
// on every sub-patch or returns where it could not; the next round shrinks the sizes around
// those points, until the proof holds or the rounds run out (Remesh::certificate says which).
// The a-priori bound of the size field alone (every surface point lies in a restricted
// Delaunay ball B(c, r), r <= s lfs(c), so d(x, Q) <= r and lfs(x) >= lfs(c) - r, whence
// s < eps / (1 + eps) would do) needs the restricted Delaunay balls to cover the surface,
// which the sampling theory of Delaunay refinement only guarantees for small eps; it is the
// size used without the certificate (certify = false). analyzeEpsSampling checks either
// independently.
#include "medialoop/medial/LfsOracle.h"
#include "medialoop/sampling/EpsCertificate.h"
#include "medialoop/sampling/EpsSampling.h"
#include "medialoop/surface/PatchBvh.h"

namespace medialoop {

struct RemeshOptions {
    double eps = 0.5;
    double sizeScale = 0;        // s in size = s lfs; 0: defaultRemeshSizeScale
    bool certify = true;         // prove the result an eps-sample, refining where the proof fails
    int maxRounds = 5;           // meshing rounds (each after the first refines around failures)
    double refineFactor = 0.6;   // sizes around a failure are multiplied by this each round
    double facetAngle = 25;      // degrees, lower bound of the Delaunay refinement (<= 30)
    double distanceFraction = 0.1;  // facet distance bound, as a fraction of the local size
    // Uniform tessellation level of the polyhedral domain; 0: remeshDomainLevel. Where the
    // domain is coarse against lfs, its projection onto the limit surface leaves gaps that
    // the certificate finds but size refinement cannot close.
    int domainLevel = 0;
    int tolExp = 6;              // tau_mesh = D 10^-m
    // Sizes are at most maxSize and, within delta of a singular extraordinary vertex (lfs -> 0,
    // no finite sampling exists, EpsSampling.h), at least minSize (absolute, at most delta / 4;
    // 0: D / 4, delta / 4).
    double minSize = 0, maxSize = 0;
    double singularRadius = 0;   // delta (absolute; 0: 1000 tau_mesh)
    // Triangles a meshing round may reach (0: no limit): where lfs comes near 0 on a curve (a
    // baseline's medial axis that cuts the surface) the sizes shrink to their floor along it
    // and the refinement would run for hours; past the limit it stops with RemeshTooLarge.
    long maxTriangles = 0;
};

// Thrown by remeshLimitSurface past RemeshOptions::maxTriangles.
struct RemeshTooLarge : InputError {
    explicit RemeshTooLarge(long sizeQueries);
};

// The Delaunay refinement asks the size field about this many times per facet it keeps
// (measured 6.0-6.1 on eight400, hand480 and bunny440 at eps 0.5 and 0.25), so maxTriangles
// is enforced as this many queries per triangle.
inline constexpr long kSizeQueriesPerTriangle = 6;

struct RemeshQuality {
    double minAngleDeg = 0;
    double fractionAtLeast25 = 0;  // of the triangles whose smallest angle is >= 25 degrees
    double angleQ01 = 0;           // 1% quantile of the triangles' smallest angles
    bool closed = false, manifold = false, outward = false, selfIntersecting = true;
    double maxProjection = 0;      // largest distance a vertex moved onto the limit surface
};

struct RemeshRound {
    long triangles = 0;
    long violations = 0, undecided = 0;  // the certificate's failing sub-patches
};

struct Remesh {
    double eps = 0;
    double sizeScale = 0;
    EpsSampling vertices;          // the vertices (on the limit surface) and triangles
    RemeshQuality quality;
    double singularRadius = 0;
    int domainLevel = 0;           // used
    std::vector<RemeshRound> rounds;
    EpsCertificate certificate;    // of the last round (empty when certify = false)
};

// The size scale s used: OPTIONS.sizeScale, else 0.8 eps with the certificate and
// 0.9 eps / (1 + eps) without.
double defaultRemeshSizeScale(const RemeshOptions& options);

Remesh remeshLimitSurface(const PatchBvh& bvh, const LfsOracle& lfs, const RemeshOptions& options,
                          const ProgressCallback& progress = {}, const CancelToken* cancel = nullptr);

// The size scale whose remesh has about TRIANGLES triangles (secant steps on log scale vs
// log count, triangles ~ scale^-2), and the probes made.
struct RemeshBudgetFit {
    Remesh remesh;
    std::vector<std::pair<double, long>> probes;  // (scale, triangles)
};
RemeshBudgetFit fitRemeshBudget(const PatchBvh& bvh, const LfsOracle& lfs, long triangles, RemeshOptions options,
                                const ProgressCallback& progress = {}, const CancelToken* cancel = nullptr);

}  // namespace medialoop
