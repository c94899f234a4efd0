#pragma once
// The certificate of the tight eps-criterion (docs/EPS_CRITERION.md): a certified maximisation,
// over a sub-patch S(T) of one patch, of a function f that is L-Lipschitz in space. f is
// sampled at a grid over T; on each grid cell the surface lies within sigma (twice the largest
// deviation from the cell's flat triangle probed at its centroid and edge midpoints, the
// convention of PatchBvh's certification) of the flat triangle, whose points are within R
// (its exact covering radius by its corners) of a corner; so f <= max f(corners) + L (R + sigma)
// on the cell. Cells whose bound does not decide are split 1-to-4, a few levels deep.
#include "medialoop/medial/LfsOracle.h"
#include "medialoop/surface/LimitSurface.h"

#include <functional>

namespace medialoop {

struct CertifiedMaxOptions {
    int level = 4;       // initial grid over T: level^2 cells
    int refine = 3;      // extra 1-to-4 splits of a cell whose bound does not decide
    double pad = 0;      // added to every sigma (round-off of positions evaluated elsewhere)
};

struct CertifiedMax {
    double lower = 0;    // the largest sampled value: sup f >= lower
    double upper = 0;    // sup f <= upper once every cell is bounded (+inf when stopped early)
    long evaluations = 0;  // calls of f
};

// Decides whether sup f over S(T) < THRESHOLD: stops at the first sample >= THRESHOLD (then
// upper = +inf) or at a cell still undecided after OPTIONS.refine splits (upper = +inf).
// With THRESHOLD = +inf it bounds sup f on the initial grid (no splits).
CertifiedMax certifiedMaximum(const LimitSurface& surface, int patch, const Vec2& a, const Vec2& b, const Vec2& c,
                              const std::function<double(const Vec3&)>& f, double lipschitz, double threshold,
                              const CertifiedMaxOptions& options);

// Largest distance from a point of the flat triangle P0 P1 P2 to its nearest corner (exact:
// the maximum of a convex function over a polygon of the triangle's Voronoi partition).
double triangleCoveringRadius(const Vec3& p0, const Vec3& p1, const Vec3& p2);

// Certified upper bound on rho = sup over S(T) of the distance to the nearest of T's corner points.
double coveringRadius(const LimitSurface& surface, int patch, const Vec2& a, const Vec2& b, const Vec2& c,
                      const CertifiedMaxOptions& options = {});

// The tight criterion: sup over S(T) of d(p, A) - eps lfs(p) < 0, A = T's corner points, lfs
// the oracle (1-Lipschitz, so the function is (1 + eps)- and hence 2-Lipschitz; the bound uses 2
// so that the test is monotone in eps). True: S(T) is eps-covered.
bool epsCovered(const LimitSurface& surface, const LfsOracle& lfs, int patch, const Vec2& a, const Vec2& b,
                const Vec2& c, double eps, const CertifiedMaxOptions& options, CertifiedMax* detail = nullptr);

}  // namespace medialoop
