#include "medialoop/medial/PointBaselines.h"
#include "base/CgalKernel.h"
#include "medialoop/base/Errors.h"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Delaunay_triangulation_cell_base_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <boost/iterator/counting_iterator.hpp>
#include <tbb/parallel_for.h>

#include <cmath>
#include <limits>

namespace medialoop {
namespace {
using cgal::Kernel;
using cgal::toPoint;
using cgal::toVec3;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<std::size_t, Kernel>;
using Tds = CGAL::Triangulation_data_structure_3<VertexBase, CGAL::Delaunay_triangulation_cell_base_3<Kernel>>;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel, Tds>;

MedialSphere unbounded(const Vec3& p, const Vec3& dir, double diameter) {
    MedialSphere m;
    m.status = SphereStatus::Unbounded;
    m.radius = kUnboundedRadiusFactor * diameter;
    m.centre = p + m.radius * dir;
    return m;
}

}  // namespace

MedialSpheres voronoiPoles(const Tessellation& foot, double diameter, const ProgressCallback& progress,
                           const CancelToken* cancel) {
    const std::size_t n = foot.vertices.size();
    if (n < 4) throw InputError("Voronoi poles need at least 4 foot points, got " + std::to_string(n));
    std::vector<std::pair<Kernel::Point_3, std::size_t>> points;
    points.reserve(n);
    for (std::size_t i = 0; i < n; ++i) points.emplace_back(toPoint(foot.vertices[i].geom.p), i);
    StageProgress stage("voronoi poles", long(n), progress, cancel);
    const Delaunay dt(points.begin(), points.end());  // spatial sort inside: deterministic
    stage.checkCancelled();

    MedialSpheres out;
    out.inner.resize(n);
    out.outer.resize(n);
    std::vector<Delaunay::Vertex_handle> vertexOf(n);
    for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) vertexOf[v->info()] = v;
    // Per foot point, the circumcentres of its finite cells and whether it has an infinite one,
    // gathered in one serial pass over the cells: CGAL's incident_cells() marks cells while it
    // walks, so it must not run on several threads at once. The scan below only reads.
    std::vector<std::vector<Vec3>> centres(n);
    std::vector<char> onHull(n, 0);
    for (auto c = dt.all_cells_begin(); c != dt.all_cells_end(); ++c) {
        const bool infinite = dt.is_infinite(c);
        const Vec3 cc = infinite ? Vec3::Zero() : toVec3(dt.dual(c));
        for (int k = 0; k < 4; ++k) {
            const auto v = c->vertex(k);
            if (dt.is_infinite(v)) continue;
            if (infinite) onHull[v->info()] = 1;
            else centres[v->info()].push_back(cc);
        }
    }
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
            const Vec3 p = foot.vertices[i].geom.p, nrm = foot.vertices[i].geom.normal();
            const Delaunay::Vertex_handle v = vertexOf[i];
            if (v == Delaunay::Vertex_handle()) {  // a duplicate of another foot point
                out.inner[i] = unbounded(p, -nrm, diameter);
                out.outer[i] = unbounded(p, nrm, diameter);
                continue;
            }
            double bestIn = -1, bestOut = -1;
            Vec3 poleIn = p, poleOut = p;
            const bool hullVertex = onHull[i];
            for (const Vec3& cc : centres[i]) {
                const double side = (cc - p).dot(nrm), d = (cc - p).norm();
                // Foot points on a flat region are coplanar up to round-off: the slivers between
                // them have circumcentres anywhere along the normal (1e15 away on a prism at
                // l = 2). An inner ball lies inside the surface, so its radius is below D; an
                // outer one beyond the unbounded radius is one.
                if (!std::isfinite(d)) continue;
                if (side < 0 && d > bestIn && d <= diameter) bestIn = d, poleIn = cc;
                if (side > 0 && d > bestOut && d < kUnboundedRadiusFactor * diameter) bestOut = d, poleOut = cc;
            }
            auto sphere = [&](const Vec3& c, double d, const Vec3& dir) {
                if (d <= 0) return unbounded(p, dir, diameter);
                MedialSphere m;
                m.centre = c;
                m.radius = d;
                return m;
            };
            out.inner[i] = sphere(poleIn, bestIn, -nrm);
            // A hull vertex's Voronoi cell is unbounded on the outside.
            out.outer[i] = hullVertex ? unbounded(p, nrm, diameter) : sphere(poleOut, bestOut, nrm);
        }
        stage.step(long(r.size()));
    });
    stage.finish();
    return out;
}

MedialSpheres shrinkingBallOnPoints(const Tessellation& foot, double diameter, double tau,
                                    const ProgressCallback& progress, const CancelToken* cancel) {
    const std::size_t n = foot.vertices.size();
    if (n < 2) throw InputError("the shrinking ball needs at least 2 foot points, got " + std::to_string(n));
    std::vector<cgal::Point> points;
    points.reserve(n);
    for (const SurfaceSample& s : foot.vertices) points.push_back(toPoint(s.geom.p));
    cgal::IndexedTree tree(boost::counting_iterator<std::size_t>(0), boost::counting_iterator<std::size_t>(n),
                           cgal::IndexedTree::Splitter(), cgal::IndexedTraits(cgal::IndexedPointMap{&points}));
    tree.build();
    auto nearest = [&](const Vec3& q, std::size_t& index) {
        cgal::IndexedSearch search(tree, toPoint(q), 1, 0.0, true, cgal::IndexedDistance(cgal::IndexedPointMap{&points}));
        index = search.begin()->first;
        return std::sqrt(search.begin()->second);
    };
    MedialSpheres out;
    out.tauMesh = tau;
    out.inner.resize(n);
    out.outer.resize(n);
    StageProgress stage("shrinking ball (points)", long(n), progress, cancel);
    const double rMax = kUnboundedRadiusFactor * diameter;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 64), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
            const Vec3 p = foot.vertices[i].geom.p;
            for (int side : {-1, +1}) {
                const Vec3 dir = double(side) * foot.vertices[i].geom.normal();
                MedialSphere m;
                double radius = rMax;
                bool bounded = false;
                for (int it = 0; it < 200; ++it) {
                    const Vec3 c = p + radius * dir;
                    std::size_t q = 0;
                    const double d = nearest(c, q);
                    // Empty (up to tau) of every other sample: done.
                    if (q == i || d >= radius - tau) break;
                    // The ball tangent at p through sample q: |p + r dir - x_q| = r.
                    const Vec3 pq = toVec3(points[q]) - p;
                    const double along = pq.dot(dir);
                    if (along <= 0) break;  // q behind the tangent plane: cannot bound this side
                    const double next = pq.squaredNorm() / (2 * along);
                    bounded = true;
                    m.touch = toVec3(points[q]);
                    ++m.iterations;
                    if (radius - next < tau) {
                        radius = next;
                        break;
                    }
                    radius = next;
                }
                if (!bounded) {
                    m = unbounded(p, dir, diameter);
                } else {
                    m.radius = radius;
                    m.centre = p + radius * dir;
                }
                (side < 0 ? out.inner : out.outer)[i] = m;
            }
        }
        stage.step(long(r.size()));
    });
    stage.finish();
    return out;
}

}  // namespace medialoop
