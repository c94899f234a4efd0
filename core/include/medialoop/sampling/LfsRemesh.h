#pragma once
// lfs-aware Delaunay remeshing of the limit surface (seed ch. 6.2): CGAL's Mesh_3 restricted-
// Delaunay surface meshing of a fine tessellation of the limit surface, with the facet-size
// field  scale * lfs  and a lower bound on the facets' angles, then every vertex moved onto
// the limit surface by the project's closest point (PatchBvh).
//
// The size field bounds the radius r_f of every facet's surface Delaunay ball B(c_f, r_f):
// r_f <= s lfs(c_f). The restricted Delaunay balls cover the surface (every surface point
// lies in the restricted Voronoi cell of its nearest vertex, whose farthest points are
// centres c_f), so d(x, Q) <= r_f, and lfs(x) >= lfs(c_f) - r_f (1-Lipschitz); hence
// d(x, Q) < eps lfs(x) as soon as s < eps / (1 + eps). The default scale is 0.9 of that
// bound; analyzeEpsSampling checks the result independently.
#include "medialoop/medial/LfsOracle.h"
#include "medialoop/sampling/EpsSampling.h"
#include "medialoop/surface/PatchBvh.h"

namespace medialoop {

struct RemeshOptions {
    double eps = 0.5;
    double sizeScale = 0;        // s in size = s lfs; 0: 0.9 eps / (1 + eps)
    double facetAngle = 25;      // degrees, lower bound of the Delaunay refinement (<= 30)
    double distanceFraction = 0.1;  // facet distance bound, as a fraction of the local size
    int domainLevel = 8;         // uniform tessellation level of the polyhedral domain
    int tolExp = 6;              // tau_mesh = D 10^-m
    // Sizes are at most maxSize and, within delta of a singular extraordinary vertex (lfs -> 0,
    // no finite sampling exists, EpsSampling.h), at least minSize (absolute; 0: D / 4, delta / 4).
    double minSize = 0, maxSize = 0;
    double singularRadius = 0;   // delta (absolute; 0: 1000 tau_mesh)
};

struct RemeshQuality {
    double minAngleDeg = 0;
    double fractionAtLeast25 = 0;  // of the triangles whose smallest angle is >= 25 degrees
    double angleQ01 = 0;           // 1% quantile of the triangles' smallest angles
    bool closed = false, manifold = false, outward = false, selfIntersecting = true;
    double maxProjection = 0;      // largest distance a vertex moved onto the limit surface
};

struct Remesh {
    double eps = 0;
    double sizeScale = 0;
    EpsSampling vertices;          // the vertices (on the limit surface) and triangles
    RemeshQuality quality;
    double singularRadius = 0;
};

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
