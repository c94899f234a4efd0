#include "medialoop/medial/MedialEnvelope.h"
#include "base/CgalTriangleTree.h"
#include "medialoop/base/Errors.h"

#include <CGAL/box_intersection_d.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numeric>

namespace medialoop {
namespace {

struct Ball {
    Vec3 c;
    double r;
};

// The vertices' balls, and the interpolated balls on each edge's and triangle's grid.
std::vector<Ball> envelopeBalls(const MedialMesh& m) {
    std::vector<Ball> balls;
    for (std::size_t i = 0; i < m.centres.size(); ++i) balls.push_back({m.centres[i], m.radii[i]});
    auto steps = [&](std::initializer_list<int> v) {
        double length = 0, rMin = std::numeric_limits<double>::infinity();
        for (int a : v) {
            rMin = std::min(rMin, m.radii[std::size_t(a)]);
            for (int b : v) length = std::max(length, (m.centres[std::size_t(a)] - m.centres[std::size_t(b)]).norm());
        }
        return std::clamp(int(std::ceil(length / std::max(0.25 * rMin, 1e-300))), 1, 64);
    };
    for (const auto& e : m.edges) {
        const int k = steps({e[0], e[1]});
        for (int i = 1; i < k; ++i) {
            const double t = double(i) / k;
            balls.push_back({(1 - t) * m.centres[std::size_t(e[0])] + t * m.centres[std::size_t(e[1])],
                             (1 - t) * m.radii[std::size_t(e[0])] + t * m.radii[std::size_t(e[1])]});
        }
    }
    for (const Tri& f : m.triangles) {
        const int k = steps({f[0], f[1], f[2]});
        for (int i = 1; i < k; ++i)
            for (int j = 1; i + j < k; ++j) {
                const double a = double(i) / k, b = double(j) / k, c = 1 - a - b;
                balls.push_back({a * m.centres[std::size_t(f[0])] + b * m.centres[std::size_t(f[1])] + c * m.centres[std::size_t(f[2])],
                                 a * m.radii[std::size_t(f[0])] + b * m.radii[std::size_t(f[1])] + c * m.radii[std::size_t(f[2])]});
            }
    }
    return balls;
}

}  // namespace

EnvelopeError medialEnvelopeError(const MedialMesh& mesh, const LimitSurface& surface, int sampleLevel, MedialSide side,
                                  const CancelToken* cancel) {
    EnvelopeError e;
    const double D = surface.diameter();
    const Tessellation samples = tessellate(surface, sampleLevel, {}, cancel);
    const std::vector<Ball> balls = envelopeBalls(mesh);
    e.surfaceSamples = long(samples.vertices.size());
    e.envelopeBalls = long(balls.size());
    if (balls.empty()) {
        e.surfaceToEnvelope = e.hausdorff = std::numeric_limits<double>::infinity();
        return e;
    }

    // Surface to envelope. An upper bound for each sample from the balls of its 16 nearest
    // centres, then every ball whose box meets the sample's box of that size.
    std::vector<cgal::Point> centres;
    for (const Ball& b : balls) centres.push_back(cgal::toPoint(b.c));
    std::vector<std::size_t> ids(centres.size());
    std::iota(ids.begin(), ids.end(), 0);
    cgal::IndexedTree kd(ids.begin(), ids.end(), cgal::IndexedTree::Splitter(), cgal::IndexedTraits(cgal::IndexedPointMap{&centres}));
    kd.build();
    const std::size_t n = samples.vertices.size();
    std::vector<double> best(n);
    tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
        if (cancel && cancel->cancelled()) return;
        const Vec3& x = samples.vertices[i].geom.p;
        cgal::IndexedSearch search(kd, cgal::toPoint(x), 16, 0, true, cgal::IndexedDistance(cgal::IndexedPointMap{&centres}));
        double d = std::numeric_limits<double>::infinity();
        for (const auto& [id, dist2] : search) d = std::min(d, std::sqrt(dist2) - balls[id].r);
        best[i] = d;
    });
    if (cancel && cancel->cancelled()) throw Cancelled();
    using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;
    std::vector<Box> ballBoxes, sampleBoxes;
    for (std::size_t b = 0; b < balls.size(); ++b) {
        const Vec3 lo = balls[b].c.array() - balls[b].r, hi = balls[b].c.array() + balls[b].r;
        ballBoxes.emplace_back(CGAL::Bbox_3(lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z()), b);
    }
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3& x = samples.vertices[i].geom.p;
        const double h = std::max(best[i], 0.0);
        sampleBoxes.emplace_back(CGAL::Bbox_3(x.x() - h, x.y() - h, x.z() - h, x.x() + h, x.y() + h, x.z() + h), i);
    }
    CGAL::box_intersection_d(ballBoxes.begin(), ballBoxes.end(), sampleBoxes.begin(), sampleBoxes.end(),
                             [&](const Box& ball, const Box& sample) {
                                 const Ball& b = balls[ball.info()];
                                 double& d = best[sample.info()];
                                 d = std::min(d, (samples.vertices[sample.info()].geom.p - b.c).norm() - b.r);
                             });
    double sum = 0;
    for (double d : best) {
        e.surfaceToEnvelope = std::max(e.surfaceToEnvelope, std::abs(d));
        sum += std::abs(d);
    }
    e.meanSurfaceToEnvelope = sum / double(std::max<std::size_t>(n, 1)) / D;
    e.surfaceToEnvelope /= D;

    // Envelope outside the solid (inner side) or inside it (outer side).
    std::vector<cgal::Triangle> triangles;
    for (const Tri& t : samples.triangles)
        triangles.emplace_back(cgal::toPoint(samples.vertices[std::size_t(t[0])].geom.p),
                               cgal::toPoint(samples.vertices[std::size_t(t[1])].geom.p),
                               cgal::toPoint(samples.vertices[std::size_t(t[2])].geom.p));
    cgal::TriangleTree tree(triangles.begin(), triangles.end());
    tree.accelerate_distance_queries();
    std::vector<double> poke(balls.size());
    tbb::parallel_for(std::size_t(0), balls.size(), [&](std::size_t b) {
        if (cancel && cancel->cancelled()) return;
        const cgal::Point c = cgal::toPoint(balls[b].c);
        const double d = std::sqrt(tree.squared_distance(c));
        // Parity along a fixed ray with irrational slopes: inside when it crosses an odd number
        // of triangles.
        const cgal::Kernel::Ray_3 ray(c, cgal::Kernel::Vector_3(0.5772156649, 0.7071067812, 0.4142135624));
        const bool insideSurface = tree.number_of_intersected_primitives(ray) % 2 == 1;
        const bool onItsSide = insideSurface == (side == MedialSide::Inner);
        poke[b] = std::max(0.0, onItsSide ? balls[b].r - d : balls[b].r + d);
    });
    if (cancel && cancel->cancelled()) throw Cancelled();
    e.envelopeOutside = *std::max_element(poke.begin(), poke.end()) / D;
    e.hausdorff = std::max(e.surfaceToEnvelope, e.envelopeOutside);
    return e;
}

}  // namespace medialoop
