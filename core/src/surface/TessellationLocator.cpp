#include "medialoop/surface/TessellationLocator.h"
#include "base/CgalKernel.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Euclidean_distance.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <boost/iterator/counting_iterator.hpp>

#include <algorithm>
#include <limits>
#include <unordered_map>

namespace medialoop {
namespace {
using cgal::Kernel;
using cgal::Point;
using Triangle = Kernel::Triangle_3;
using TriangleIt = std::vector<Triangle>::const_iterator;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_triangle_primitive<Kernel, TriangleIt>>>;

// Kd-tree over vertex indices, positions looked up in a flat array.
using VertexPointMap = cgal::IndexedPointMap;
using VertexTraits = cgal::IndexedTraits;
using VertexDistance = cgal::IndexedDistance;
using VertexSearch = cgal::IndexedSearch;
using VertexTree = cgal::IndexedTree;
using cgal::toPoint;
Vec3 toVec(const Point& p) { return {p.x(), p.y(), p.z()}; }

// Barycentric coordinates of P (in or near the plane of ABC), clamped to the triangle.
std::array<double, 3> barycentric(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p) {
    const Vec3 e0 = b - a, e1 = c - a, q = p - a;
    const double d00 = e0.dot(e0), d01 = e0.dot(e1), d11 = e1.dot(e1), d20 = q.dot(e0), d21 = q.dot(e1);
    const double den = d00 * d11 - d01 * d01;
    if (!(den > 0)) return {1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0};
    double w1 = (d11 * d20 - d01 * d21) / den, w2 = (d00 * d21 - d01 * d20) / den;
    w1 = std::clamp(w1, 0.0, 1.0);
    w2 = std::clamp(w2, 0.0, 1.0);
    if (w1 + w2 > 1) {
        const double s = w1 + w2;
        w1 /= s;
        w2 /= s;
    }
    return {1 - w1 - w2, w1, w2};
}

}  // namespace

struct TessellationLocator::Impl {
    std::vector<Point> points;                  // per vertex
    std::vector<Tri> triangles;                 // per triangle
    std::vector<int> trianglePatch;             // per triangle
    std::vector<std::array<Vec2, 3>> cornerUV;  // per triangle: corners' (u, v) in its patch
    std::vector<Triangle> primitives;           // the non-degenerate triangles
    std::vector<int> primitiveTriangle;         // primitive -> triangle index
    Tree tree;
    VertexTree vertexTree;

    explicit Impl(const Tessellation& t)
        : vertexTree(boost::counting_iterator<std::size_t>(0), boost::counting_iterator<std::size_t>(t.vertices.size()),
                     VertexTree::Splitter(), VertexTraits(VertexPointMap{&points})) {
        points.reserve(t.vertices.size());
        for (const SurfaceSample& s : t.vertices) points.push_back(toPoint(s.geom.p));
        triangles = t.triangles;
        trianglePatch.resize(t.triangles.size(), 0);
        cornerUV.resize(t.triangles.size());
        // Per patch: global vertex -> local index, built only for patches that have triangles.
        std::vector<std::unordered_map<int, int>> local(t.patchVertexIds.size());
        for (std::size_t ti = 0; ti < t.triangles.size(); ++ti) {
            const int k = ti < t.trianglePatch.size() ? t.trianglePatch[ti] : t.vertices[std::size_t(t.triangles[ti][0])].patch;
            trianglePatch[ti] = k;
            if (std::size_t(k) < local.size() && local[std::size_t(k)].empty())
                for (std::size_t j = 0; j < t.patchVertexIds[std::size_t(k)].size(); ++j)
                    local[std::size_t(k)][t.patchVertexIds[std::size_t(k)][j]] = int(j);
            for (int c = 0; c < 3; ++c) {
                const int g = t.triangles[ti][std::size_t(c)];
                const SurfaceSample& s = t.vertices[std::size_t(g)];
                Vec2 uv(s.u, s.v);  // right when the vertex was evaluated by this patch
                if (std::size_t(k) < local.size()) {
                    const auto it = local[std::size_t(k)].find(g);
                    if (it != local[std::size_t(k)].end()) uv = t.patchUV[std::size_t(k)][std::size_t(it->second)];
                }
                cornerUV[ti][std::size_t(c)] = uv;
            }
            const Triangle tri(points[std::size_t(t.triangles[ti][0])], points[std::size_t(t.triangles[ti][1])],
                               points[std::size_t(t.triangles[ti][2])]);
            if (tri.is_degenerate()) continue;
            primitives.push_back(tri);
            primitiveTriangle.push_back(int(ti));
        }
        if (!primitives.empty()) {
            tree.insert(primitives.cbegin(), primitives.cend());
            tree.build();
        }
        if (!points.empty()) vertexTree.build();  // here, so that concurrent queries only read
    }
};

TessellationLocator::TessellationLocator(const Tessellation& t) : impl_(std::make_unique<Impl>(t)) {}
TessellationLocator::~TessellationLocator() = default;

int TessellationLocator::numTriangles() const { return int(impl_->triangles.size()); }
int TessellationLocator::numVertices() const { return int(impl_->points.size()); }

std::optional<TessellationHit> TessellationLocator::raycast(const Vec3& origin, const Vec3& direction) const {
    const Impl& m = *impl_;
    if (m.primitives.empty() || !(direction.squaredNorm() > 0) || !origin.allFinite() || !direction.allFinite())
        return std::nullopt;
    const Kernel::Ray_3 ray(toPoint(origin), Kernel::Vector_3(direction.x(), direction.y(), direction.z()));
    const auto hit = m.tree.first_intersection(ray);
    if (!hit) return std::nullopt;
    Vec3 p;
    if (const Point* q = boost::get<Point>(&hit->first)) {
        p = toVec(*q);
    } else if (const Kernel::Segment_3* s = boost::get<Kernel::Segment_3>(&hit->first)) {
        // The ray runs in the triangle's plane: the end nearer the origin.
        const Vec3 a = toVec(s->source()), b = toVec(s->target());
        p = (a - origin).squaredNorm() <= (b - origin).squaredNorm() ? a : b;
    } else {
        return std::nullopt;
    }
    TessellationHit h;
    h.triangle = m.primitiveTriangle[std::size_t(hit->second - m.primitives.cbegin())];
    h.patch = m.trianglePatch[std::size_t(h.triangle)];
    h.point = p;
    h.t = (p - origin).dot(direction) / direction.squaredNorm();
    const Tri& tri = m.triangles[std::size_t(h.triangle)];
    const std::array<double, 3> w = barycentric(toVec(m.points[std::size_t(tri[0])]), toVec(m.points[std::size_t(tri[1])]),
                                                toVec(m.points[std::size_t(tri[2])]), p);
    const auto& uv = m.cornerUV[std::size_t(h.triangle)];
    const Vec2 q = w[0] * uv[0] + w[1] * uv[1] + w[2] * uv[2];
    h.u = q.x();
    h.v = q.y();
    return h;
}

int TessellationLocator::nearestVertex(const Vec3& p) const {
    const Impl& m = *impl_;
    if (m.points.empty()) return -1;
    VertexSearch search(m.vertexTree, toPoint(p), 1, 0.0, true, VertexDistance(VertexPointMap{&m.points}));
    const auto it = search.begin();
    return it == search.end() ? -1 : int(it->first);
}

}  // namespace medialoop
