#include "medialoop/medial/SphereEmptiness.h"
#include "medialoop/base/Errors.h"
#include "medialoop/base/Parameters.h"
#include "medialoop/surface/Tessellation.h"
#include "base/CgalKernel.h"

#include <boost/iterator/counting_iterator.hpp>
#include <tbb/parallel_for.h>
#include <tbb/blocked_range.h>

#include <algorithm>
#include <cmath>

namespace medialoop {

SphereEmptinessReport checkSphereEmptiness(const LimitSurface& surface, const MedialSpheres& spheres, int denseLevel,
                                           double tolerance, const ProgressCallback& progress,
                                           const CancelToken* cancel) {
    checkRange(kTessellationLevel, denseLevel);
    if (!(tolerance >= 0)) throw InputError("emptiness tolerance must be >= 0");
    SphereEmptinessReport rep;
    rep.denseLevel = denseLevel;
    rep.tolerance = tolerance;
    const double D = surface.diameter();
    std::vector<cgal::Point> points;
    {
        // The tessellation's samples carry derivatives; only the positions stay.
        const Tessellation dense = tessellate(surface, denseLevel, progress, cancel);
        points.reserve(dense.vertices.size());
        for (const SurfaceSample& s : dense.vertices) points.push_back(cgal::toPoint(s.geom.p));
    }
    rep.densePoints = long(points.size());
    cgal::IndexedTree tree(boost::counting_iterator<std::size_t>(0), boost::counting_iterator<std::size_t>(points.size()),
                                 cgal::IndexedTree::Splitter(), cgal::IndexedTraits(cgal::IndexedPointMap{&points}));
    tree.build();  // now, so that the parallel queries only read
    const long n = long(spheres.inner.size());
    StageProgress stage("emptiness check", 2 * n, progress, cancel);
    // Per-index results combined in index order: the same figures for any thread count.
    std::vector<double> depth(2 * n, -1);
    tbb::parallel_for(tbb::blocked_range<long>(0, 2 * n, 256), [&](const tbb::blocked_range<long>& range) {
        for (long i = range.begin(); i != range.end(); ++i) {
            const MedialSphere& m = i < n ? spheres.inner[i] : spheres.outer[i - n];
            if (m.status == SphereStatus::Unbounded || !std::isfinite(m.radius)) continue;
            cgal::IndexedSearch nn(tree, cgal::toPoint(m.centre), 1, 0, true, cgal::IndexedDistance(cgal::IndexedPointMap{&points}));
            depth[i] = std::max(0.0, (m.radius - std::sqrt(nn.begin()->second)) / D);
        }
        stage.step(long(range.size()));
    });
    stage.finish();
    for (double d : depth) {
        if (d < 0) continue;
        ++rep.spheresChecked;
        rep.worstPenetration = std::max(rep.worstPenetration, d);
        if (d > tolerance) ++rep.penetrating;
    }
    return rep;
}

}  // namespace medialoop
