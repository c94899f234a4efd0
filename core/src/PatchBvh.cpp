#include "medialoop/PatchBvh.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <limits>

namespace medialoop {
namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

struct HullBox {
    Kernel::Iso_cuboid_3 box;
    int patch;
};

// AABB-tree primitive over a patch's hull box; the box is its own datum.
struct HullBoxPrimitive {
    using Id = int;
    using Point = Kernel::Point_3;
    using Datum = Kernel::Iso_cuboid_3;
    HullBoxPrimitive() = default;
    explicit HullBoxPrimitive(std::vector<HullBox>::const_iterator it) : box_(it->box), id_(it->patch) {}
    const Datum& datum() const { return box_; }
    Id id() const { return id_; }
    Point reference_point() const { return box_.min(); }
private:
    Datum box_;
    Id id_ = -1;
};

using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, HullBoxPrimitive>>;

// Outward hull planes n.x <= d.
struct HullPlanes {
    std::vector<Vec3> normals;
    std::vector<double> offsets;
};

}  // namespace

struct PatchBvh::Impl {
    std::vector<HullBox> boxes;
    std::vector<HullPlanes> planes;
    Tree tree;
};

PatchBvh::~PatchBvh() = default;

PatchBvh::PatchBvh(const LimitSurface& surface, int startLevel, const ProgressCallback& progress,
                   const CancelToken* cancel)
    : surface_(surface), grid_(buildPatchSampleGrid(surface, startLevel, progress, cancel)),
      impl_(std::make_unique<Impl>()) {
    const int K = surface.numPatches();
    const double pad = 1e-9 * surface.diameter();
    impl_->planes.resize(K);
    for (int k = 0; k < K; ++k) {
        const PatchInfo& info = surface.patch(k);
        Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
        for (const Vec3& p : info.patchPoints) {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
        lo.array() -= pad;
        hi.array() += pad;
        impl_->boxes.push_back({Kernel::Iso_cuboid_3(lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z()), k});
        HullPlanes& hp = impl_->planes[k];
        for (const Tri& t : info.hullTriangles) {
            const Vec3& a = info.patchPoints[t[0]];
            Vec3 n = (info.patchPoints[t[1]] - a).cross(info.patchPoints[t[2]] - a);
            const double len = n.norm();
            if (!(len > 0)) continue;
            n /= len;
            hp.normals.push_back(n);
            hp.offsets.push_back(n.dot(a) + pad);
        }
    }
    impl_->tree.insert(impl_->boxes.cbegin(), impl_->boxes.cend());
    impl_->tree.build();
}

double PatchBvh::hullDistanceLowerBound(int k, const Vec3& q) const {
    // For a convex polytope the largest signed plane distance never exceeds the true distance.
    const HullPlanes& hp = impl_->planes[k];
    double lb = 0;
    for (std::size_t i = 0; i < hp.normals.size(); ++i) lb = std::max(lb, hp.normals[i].dot(q) - hp.offsets[i]);
    const auto& box = impl_->boxes[k].box;
    double bx = 0;
    for (int c = 0; c < 3; ++c) {
        double d = std::max({box.min()[c] - q[c], 0.0, q[c] - box.max()[c]});
        bx += d * d;
    }
    return std::max(lb, std::sqrt(bx));
}

std::vector<std::pair<double, int>> PatchBvh::candidates(const Vec3& c, double r) const {
    std::vector<int> ids;
    const Kernel::Sphere_3 ball(Kernel::Point_3(c.x(), c.y(), c.z()), r * r);
    impl_->tree.all_intersected_primitives(ball, std::back_inserter(ids));
    std::vector<std::pair<double, int>> out;
    out.reserve(ids.size());
    for (int k : ids) {
        const double lb = hullDistanceLowerBound(k, c);
        if (lb <= r) out.emplace_back(lb, k);
    }
    std::sort(out.begin(), out.end());
    return out;
}

SurfaceHit PatchBvh::nearest(const Vec3& q, double radius, const ClosestPointOptions& options) const {
    SurfaceHit best;
    best.distance = radius;
    const auto cands = candidates(q, radius);
    best.candidates = int(cands.size());
    for (const auto& [lb, k] : cands) {
        if (lb >= best.distance) break;  // sorted: no later patch can be closer
        PatchPoint pp = closestPointOnPatch(surface_, grid_, k, q, options);
        ++best.closestPointCalls;
        best.newtonIterations += pp.iterations;
        if (pp.distance < best.distance) {
            best.patch = k;
            best.u = pp.u;
            best.v = pp.v;
            best.p = pp.p;
            best.distance = pp.distance;
            if (options.stopBelow > 0 && pp.distance < options.stopBelow) break;
        }
    }
    return best;
}

}  // namespace medialoop
