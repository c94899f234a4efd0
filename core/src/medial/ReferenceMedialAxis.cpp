#include "medialoop/medial/ReferenceMedialAxis.h"
#include "base/CgalKernel.h"

#include <boost/iterator/counting_iterator.hpp>
#include <tbb/parallel_for.h>

#include <cmath>
#include <limits>

namespace medialoop {

struct PointSetBalls::Impl {
    std::vector<cgal::Point> points;
    cgal::IndexedTree tree;
    explicit Impl(const std::vector<Vec3>& p)
        : points(toPoints(p)),
          tree(boost::counting_iterator<std::size_t>(0), boost::counting_iterator<std::size_t>(p.size()),
               cgal::IndexedTree::Splitter(), cgal::IndexedTraits(cgal::IndexedPointMap{&points})) {
        tree.build();  // here, so that concurrent queries only read
    }
    static std::vector<cgal::Point> toPoints(const std::vector<Vec3>& p) {
        std::vector<cgal::Point> out;
        out.reserve(p.size());
        for (const Vec3& v : p) out.push_back(cgal::toPoint(v));
        return out;
    }
    // Index of the nearest point and its squared distance.
    std::pair<std::size_t, double> nearest(const Vec3& q) const {
        cgal::IndexedSearch s(tree, cgal::toPoint(q), 1, 0.0, true, cgal::IndexedDistance(cgal::IndexedPointMap{&points}));
        return {s.begin()->first, s.begin()->second};
    }
};

PointSetBalls::PointSetBalls(std::vector<Vec3> points) : points_(std::move(points)) {
    if (!points_.empty()) impl_ = std::make_unique<Impl>(points_);
}
PointSetBalls::~PointSetBalls() = default;

double PointSetBalls::nearestDistance(const Vec3& q) const {
    if (!impl_) return std::numeric_limits<double>::infinity();
    return std::sqrt(impl_->nearest(q).second);
}

double PointSetBalls::largestTangentBall(const Vec3& p, const Vec3& dir, double startRadius) const {
    if (!impl_) return std::numeric_limits<double>::infinity();
    double r = startRadius;
    bool bounded = false;
    // Each step moves to the ball tangent at P through the nearest point to the centre, which
    // is strictly inside the current ball; r strictly decreases and ends when the nearest point
    // is not inside, i.e. none is. Relative slack 1e-13: round-off in |q - c|, not a tolerance.
    for (int it = 0; it < 1000; ++it) {
        const auto [index, d2] = impl_->nearest(p + r * dir);
        const Vec3 w = points_[index] - p;
        const double h = w.dot(dir);
        if (!(h > 0) || d2 >= r * r * (1 - 1e-13)) break;
        const double next = w.squaredNorm() / (2 * h);
        if (!(next < r)) break;
        r = next;
        bounded = true;
    }
    return bounded ? r : std::numeric_limits<double>::infinity();
}

ReferenceMedialAxis computeReferenceMedialAxis(const TriMesh& control, long minPoints, const ProgressCallback& progress,
                                               const CancelToken* cancel) {
    ReferenceMedialAxis ref;
    ref.surface = loopLimitPoints(control, minPoints, cancel);
    const std::vector<Vec3>& pts = ref.surface.points;
    const std::size_t n = pts.size();
    ref.diameter = boundingBoxDiameter(pts);
    ref.limitPoints = std::make_shared<PointSetBalls>(pts);
    ref.innerRadius.resize(n);
    ref.outerRadius.resize(n);
    StageProgress stage("reference medial axis", long(n), progress, cancel);
    // An inner ball fits in the bounding box; an outer ball larger than 100 D is a half-space
    // as far as lfs on the surface is concerned.
    const double D = ref.diameter;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
            stage.checkCancelled();  // per point: near-spherical shapes make one take milliseconds
            const Vec3& nrm = ref.surface.normals[i];
            ref.innerRadius[i] = ref.limitPoints->largestTangentBall(pts[i], -nrm, D);
            ref.outerRadius[i] = ref.limitPoints->largestTangentBall(pts[i], nrm, 100 * D);
        }
        stage.step(long(r.size()));
    });
    stage.finish();
    std::vector<Vec3> centres;
    centres.reserve(2 * n);
    for (std::size_t i = 0; i < n; ++i) {
        if (std::isfinite(ref.innerRadius[i])) centres.push_back(pts[i] - ref.innerRadius[i] * ref.surface.normals[i]);
        if (std::isfinite(ref.outerRadius[i])) centres.push_back(pts[i] + ref.outerRadius[i] * ref.surface.normals[i]);
    }
    ref.centres = std::make_shared<PointSetBalls>(std::move(centres));
    ref.lfs.resize(n);
    tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) { ref.lfs[i] = ref.lfsAt(pts[i]); });
    return ref;
}

}  // namespace medialoop
