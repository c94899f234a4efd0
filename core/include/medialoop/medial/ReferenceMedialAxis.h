#pragma once
// An independent reference for the medial axis and lfs of the limit surface: exact limit
// points of a Loop refinement with at least 200k vertices (mesh/LoopLimitPoints.h, no
// OpenSubdiv), and at each the exact largest ball tangent there and empty of all of them, on
// either side (a shrinking ball over a kd-tree of the points, stopped only when no point lies
// strictly inside). lfs_ref(x) is the distance from x to the nearest bounded ball centre.
// It shares no code with the sphere search (MedialSpheres.h) or the soups, so a test or an
// `analyze` run that compares them finds errors of either.
//
// What it is accurate to: a ball empty of the points can be larger than one empty of the
// surface by slipping between points; with spacing s its radius is too large by O(s^2 / r),
// and the centres are discrete, so lfs_ref overestimates lfs by up to about half the centre
// spacing. Both make the reference lenient, never stricter than the truth: a violation
// found against it is a violation.
#include "medialoop/mesh/LoopLimitPoints.h"

#include <memory>

namespace medialoop {

constexpr long kReferencePointsDefault = 200000;

// Nearest-point and largest-empty-tangent-ball queries over a fixed point set (a kd-tree);
// thread-safe const queries.
class PointSetBalls {
public:
    explicit PointSetBalls(std::vector<Vec3> points);
    ~PointSetBalls();
    PointSetBalls(const PointSetBalls&) = delete;
    PointSetBalls& operator=(const PointSetBalls&) = delete;
    double nearestDistance(const Vec3& q) const;  // +inf for an empty set
    // The largest ball tangent at P (unit direction DIR into the ball) with no point strictly
    // inside, found by shrinking from START_RADIUS; +inf if none bounds it below that.
    double largestTangentBall(const Vec3& p, const Vec3& dir, double startRadius) const;
    const std::vector<Vec3>& points() const { return points_; }
private:
    struct Impl;
    std::vector<Vec3> points_;
    std::unique_ptr<Impl> impl_;
};

struct ReferenceMedialAxis {
    LoopLimitPoints surface;
    double diameter = 0;
    // Per limit point; +inf where the ball is unbounded (outside a convex hull point).
    std::vector<double> innerRadius, outerRadius;
    std::vector<double> lfs;  // lfs_ref at each limit point
    std::shared_ptr<const PointSetBalls> limitPoints, centres;  // centres: the bounded ones
    double lfsAt(const Vec3& q) const { return centres->nearestDistance(q); }
};

ReferenceMedialAxis computeReferenceMedialAxis(const TriMesh& control, long minPoints = kReferencePointsDefault,
                                               const ProgressCallback& progress = {}, const CancelToken* cancel = nullptr);

}  // namespace medialoop
