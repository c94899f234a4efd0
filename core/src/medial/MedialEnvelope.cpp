#include "medialoop/medial/MedialEnvelope.h"
#include "base/CgalTriangleTree.h"
#include "medialoop/base/Errors.h"
#include "medialoop/mesh/ShapeGenerators.h"
#include "medial/SlabPlanes.h"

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

std::vector<SlabPlane> slabPlanes(const MedialMesh& m, const Tri& t) {
    const Vec3 c0 = m.centres[std::size_t(t[0])];
    const double r0 = m.radii[std::size_t(t[0])];
    const Vec3 e1 = m.centres[std::size_t(t[1])] - c0, e2 = m.centres[std::size_t(t[2])] - c0;
    const Vec3 normal = e1.cross(e2);
    if (!(normal.norm() > 1e-14 * e1.squaredNorm())) return {};
    // The normal's part in the triangle's plane fixes the radii's slope: n . e_i = r0 - r_i.
    Eigen::Matrix2d g;
    g << e1.dot(e1), e1.dot(e2), e1.dot(e2), e2.dot(e2);
    const Eigen::Vector2d xy = g.ldlt().solve(Eigen::Vector2d(r0 - m.radii[std::size_t(t[1])], r0 - m.radii[std::size_t(t[2])]));
    const Vec3 inPlane = xy.x() * e1 + xy.y() * e2;
    const double across2 = 1 - inPlane.squaredNorm();
    if (!(across2 > 0)) return {};
    std::vector<SlabPlane> planes;
    for (double sign : {1.0, -1.0}) {
        const Vec3 n = inPlane + sign * std::sqrt(across2) * normal.normalized();
        planes.push_back({n, n.dot(c0) + r0});
    }
    return planes;
}

TriMesh medialEnvelopeMesh(const MedialMesh& m, int sphereLevel, int coneSegments) {
    TriMesh out;
    const TriMesh unit = makeIcosphere(sphereLevel);
    for (std::size_t v = 0; v < m.centres.size(); ++v) {
        const int base = int(out.points.size());
        for (const Vec3& p : unit.points) out.points.push_back(m.centres[v] + m.radii[v] * p.normalized());
        for (const Tri& t : unit.faces) out.faces.push_back({t[0] + base, t[1] + base, t[2] + base});
    }
    // A cone touches both spheres along circles: at angle alpha off the plane normal to the axis,
    // sin alpha = (r1 - r2) / d, on sphere i at c_i + r_i sin(alpha) u, of radius r_i cos(alpha).
    const int k = std::max(3, coneSegments);
    for (const auto& e : m.edges) {
        const Vec3 c1 = m.centres[std::size_t(e[0])], c2 = m.centres[std::size_t(e[1])];
        const double r1 = m.radii[std::size_t(e[0])], r2 = m.radii[std::size_t(e[1])];
        const double d = (c2 - c1).norm();
        if (!(d > std::abs(r1 - r2))) continue;  // one ball holds the other: no cone
        const Vec3 u = (c2 - c1) / d;
        const double s = (r1 - r2) / d, c = std::sqrt(1 - s * s);
        const Vec3 a = u.unitOrthogonal(), b = u.cross(a);
        const int base = int(out.points.size());
        for (int i = 0; i < k; ++i) {
            const double phi = 2 * M_PI * i / k;
            const Vec3 dir = std::cos(phi) * a + std::sin(phi) * b;
            out.points.push_back(c1 + r1 * (s * u + c * dir));
            out.points.push_back(c2 + r2 * (s * u + c * dir));
        }
        for (int i = 0; i < k; ++i) {
            const int j = (i + 1) % k;
            out.faces.push_back({base + 2 * i, base + 2 * j, base + 2 * i + 1});
            out.faces.push_back({base + 2 * j, base + 2 * j + 1, base + 2 * i + 1});
        }
    }
    for (const Tri& t : m.triangles)
        for (const SlabPlane& plane : slabPlanes(m, t)) {
            const int base = int(out.points.size());
            for (int v : t) out.points.push_back(m.centres[std::size_t(v)] + m.radii[std::size_t(v)] * plane.normal);
            out.faces.push_back({base, base + 1, base + 2});
        }
    return out;
}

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
