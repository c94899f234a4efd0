#pragma once
// Which patches can come near a ball? A CGAL AABB tree over the boxes of the patches' patch
// points, refined by slabs along 10 more directions (a 26-DOP around the points, which holds
// their convex hull, the seed's bound, ch. 3.2, 4.3); plus the
// branch-and-bound nearest-surface-point query the sphere search is built on.
#include "medialoop/surface/PatchClosestPoint.h"

#include <memory>

namespace medialoop {

struct SurfaceHit {
    int patch = -1;  // -1: nothing closer than the search radius
    double u = 0, v = 0;
    Vec3 p = Vec3::Zero();
    double distance = 0;
    int closestPointCalls = 0;
    int newtonIterations = 0;
    int candidates = 0;
};

class PatchBvh {
public:
    // SURFACE must outlive the BVH; the bounds come from LimitSurface::patch(k).patchPoints.
    PatchBvh(const LimitSurface& surface, int startLevel, const ProgressCallback& progress = {},
             const CancelToken* cancel = nullptr);
    ~PatchBvh();
    PatchBvh(const PatchBvh&) = delete;
    PatchBvh& operator=(const PatchBvh&) = delete;

    const LimitSurface& surface() const { return surface_; }
    const PatchSampleGrid& grid() const { return grid_; }

    // Patches whose 26-DOP may meet the closed ball B(c, r), with a lower bound on their
    // distance to C, sorted by it (ties by patch index).
    std::vector<std::pair<double, int>> candidates(const Vec3& c, double r) const;

    // A lower bound on the distance from Q to patch K (0 inside its 26-DOP).
    double patchDistanceLowerBound(int k, const Vec3& q) const;

    // Nearest point of the surface to Q among points closer than RADIUS. With
    // options.stopBelow > 0 it returns the first point found closer than that.
    SurfaceHit nearest(const Vec3& q, double radius, const ClosestPointOptions& options) const;

    // Some surface point closer than RADIUS, near the nearest one, or patch -1 if there is
    // none: cheaper than nearest() while the ball is far from empty.
    SurfaceHit pointInside(const Vec3& q, double radius, const ClosestPointOptions& options) const;

private:
    void buildCertificationBounds();
    // Branch and bound over the patches' lower bounds; FIRST_INSIDE: stop at the first point
    // closer than RADIUS.
    SurfaceHit search(const Vec3& q, double radius, const ClosestPointOptions& options, bool firstInside) const;

    struct Impl;
    const LimitSurface& surface_;
    PatchSampleGrid grid_;
    std::unique_ptr<Impl> impl_;
};

}  // namespace medialoop
