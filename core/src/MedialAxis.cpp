#include "medialoop/MedialAxis.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <tbb/parallel_for.h>

#include <cmath>
#include <limits>

namespace medialoop {
namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangle = Kernel::Triangle_3;
using TriangleIt = std::vector<Triangle>::const_iterator;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_triangle_primitive<Kernel, TriangleIt>>>;

Kernel::Point_3 toPoint(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

MedialSoup buildSoup(const Tessellation& foot, const std::vector<MedialSphere>& spheres) {
    MedialSoup s;
    s.points.reserve(spheres.size());
    s.radii.reserve(spheres.size());
    for (const MedialSphere& m : spheres) {
        s.points.push_back(m.centre);
        s.radii.push_back(m.radius);
    }
    for (const Tri& t : foot.triangles) {
        const bool bounded = spheres[t[0]].status != SphereStatus::Unbounded &&
                             spheres[t[1]].status != SphereStatus::Unbounded &&
                             spheres[t[2]].status != SphereStatus::Unbounded;
        if (bounded) s.triangles.push_back(t);
        else ++s.droppedTriangles;
    }
    return s;
}

// One soup's distance oracle; empty soups answer +inf.
struct SoupTree {
    std::vector<Triangle> triangles;
    Tree tree;
    explicit SoupTree(const MedialSoup& soup) {
        for (const Tri& t : soup.triangles) {
            Triangle tri(toPoint(soup.points[t[0]]), toPoint(soup.points[t[1]]), toPoint(soup.points[t[2]]));
            // Zero-area soup triangles (collapsed medial points) still matter as segments or
            // points, but CGAL's primitive needs a proper triangle for closest points.
            triangles.push_back(tri);
        }
        if (!triangles.empty()) {
            tree.insert(triangles.cbegin(), triangles.cend());
            tree.build();
            tree.accelerate_distance_queries();  // built here, so concurrent queries only read
        }
    }
    double distance2(const Kernel::Point_3& q) const {
        if (triangles.empty()) return std::numeric_limits<double>::infinity();
        return tree.squared_distance(q);
    }
    Kernel::Point_3 closest(const Kernel::Point_3& q) const { return tree.closest_point(q); }
};

}  // namespace

MedialAxis buildMedialAxis(const Tessellation& foot, const MedialSpheres& spheres) {
    return {buildSoup(foot, spheres.inner), buildSoup(foot, spheres.outer)};
}

struct LfsOracle::Impl {
    SoupTree inner, outer;
    explicit Impl(const MedialAxis& a) : inner(a.inner), outer(a.outer) {}
};

LfsOracle::LfsOracle(const MedialAxis& axis) : impl_(std::make_unique<Impl>(axis)) {}
LfsOracle::~LfsOracle() = default;

double LfsOracle::lfs(const Vec3& q) const {
    const auto p = toPoint(q);
    return std::sqrt(std::min(impl_->inner.distance2(p), impl_->outer.distance2(p)));
}

std::vector<double> LfsOracle::lfs(const std::vector<Vec3>& qs) const {
    std::vector<double> out(qs.size());
    tbb::parallel_for(std::size_t(0), qs.size(), [&](std::size_t i) { out[i] = lfs(qs[i]); });
    return out;
}

Vec3 LfsOracle::nearestMedialPoint(const Vec3& q) const {
    const auto p = toPoint(q);
    const bool useInner = impl_->inner.distance2(p) <= impl_->outer.distance2(p);
    const SoupTree& t = useInner ? impl_->inner : impl_->outer;
    if (t.triangles.empty()) return q;
    const auto c = t.closest(p);
    return {c.x(), c.y(), c.z()};
}

}  // namespace medialoop
