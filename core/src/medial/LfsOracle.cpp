#include "medialoop/medial/LfsOracle.h"
#include "base/CgalTriangleTree.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <tbb/parallel_for.h>

#include <cmath>
#include <limits>

namespace medialoop {
namespace {
using cgal::Kernel;
using cgal::toPoint;
using cgal::Triangle;
using Tree = cgal::TriangleTree;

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
};

}  // namespace

struct LfsOracle::Impl {
    SoupTree inner, outer;
    double margin;
    Impl(const MedialAxis& a, double m) : inner(a.inner), outer(a.outer), margin(m) {}
};

LfsOracle::LfsOracle(const MedialAxis& axis, double margin) : impl_(std::make_unique<Impl>(axis, margin)) {}
double LfsOracle::margin() const { return impl_->margin; }
LfsOracle::~LfsOracle() = default;

double LfsOracle::lfs(const Vec3& q) const {
    const auto p = toPoint(q);
    return std::sqrt(std::min(impl_->inner.distance2(p), impl_->outer.distance2(p))) / impl_->margin;
}

std::vector<double> LfsOracle::lfs(const std::vector<Vec3>& qs) const {
    std::vector<double> out(qs.size());
    tbb::parallel_for(std::size_t(0), qs.size(), [&](std::size_t i) { out[i] = lfs(qs[i]); });
    return out;
}

double LfsOracle::lfs(const Vec3& q, LfsSide& side) const {
    const auto p = toPoint(q);
    const double inner = impl_->inner.distance2(p), outer = impl_->outer.distance2(p);
    side = inner <= outer ? LfsSide::Inner : LfsSide::Outer;
    return std::sqrt(std::min(inner, outer)) / impl_->margin;
}

std::vector<double> LfsOracle::lfs(const std::vector<Vec3>& qs, std::vector<LfsSide>& side) const {
    std::vector<double> out(qs.size());
    side.assign(qs.size(), LfsSide::Inner);
    tbb::parallel_for(std::size_t(0), qs.size(), [&](std::size_t i) { out[i] = lfs(qs[i], side[i]); });
    return out;
}

}  // namespace medialoop
