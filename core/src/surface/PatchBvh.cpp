#include "medialoop/surface/PatchBvh.h"
#include "base/CgalKernel.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Euclidean_distance.h>
#include <boost/iterator/counting_iterator.hpp>
#include <boost/property_map/function_property_map.hpp>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <limits>

namespace medialoop {
namespace {
using cgal::Kernel;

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
// Kd-tree over the grid samples (indices into a flat array of their positions).
using SamplePointMap = cgal::IndexedPointMap;
using SampleTraits = cgal::IndexedTraits;
using SampleDistance = cgal::IndexedDistance;
using SampleSearch = cgal::IndexedSearch;
using SampleTree = cgal::IndexedTree;
using GridTriangleIt = std::vector<Kernel::Triangle_3>::const_iterator;
using GridTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_triangle_primitive<Kernel, GridTriangleIt>>>;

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
    // The level-l' grid triangles of all patches, and per patch how far the surface strays
    // from them: d(q, patch) >= d(q, its grid triangles) - sag[k].
    std::vector<Kernel::Triangle_3> gridTriangles;
    std::vector<double> sag;
    double maxSag = 0;
    GridTree gridTree;
    std::vector<Kernel::Point_3> samplePoints;  // patch k's samples at [k * M, (k + 1) * M)
    std::unique_ptr<SampleTree> sampleTree;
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

    // Sag of each patch off its grid, measured at the grid triangles' centroids and edge
    // midpoints; doubled for what the probes miss between them.
    const auto& g = grid_;
    const int T = int(g.triangles.size());
    impl_->gridTriangles.resize(std::size_t(K) * T);
    impl_->sag.assign(K, 0.0);
    tbb::parallel_for(0, K, [&](int k) {
        const auto& P = g.positions[k];
        double sag = 0;
        for (int t = 0; t < T; ++t) {
            const Tri& tri = g.triangles[t];
            const Vec3 a = P[tri[0]], b = P[tri[1]], c = P[tri[2]];
            impl_->gridTriangles[std::size_t(k) * T + t] =
                Kernel::Triangle_3({a.x(), a.y(), a.z()}, {b.x(), b.y(), b.z()}, {c.x(), c.y(), c.z()});
            const Vec2 ua = g.uv[tri[0]], ub = g.uv[tri[1]], uc = g.uv[tri[2]];
            const Vec2 probes[4] = {(ua + ub + uc) / 3, (ua + ub) / 2, (ub + uc) / 2, (uc + ua) / 2};
            const Vec3 lin[4] = {(a + b + c) / 3, (a + b) / 2, (b + c) / 2, (c + a) / 2};
            for (int i = 0; i < 4; ++i)
                sag = std::max(sag, (surface.position(k, probes[i].x(), probes[i].y()) - lin[i]).norm());
        }
        impl_->sag[k] = 2 * sag + 1e-9 * surface.diameter();
    });
    for (double s : impl_->sag) impl_->maxSag = std::max(impl_->maxSag, s);
    impl_->gridTree.insert(impl_->gridTriangles.cbegin(), impl_->gridTriangles.cend());
    impl_->gridTree.build();
    impl_->gridTree.accelerate_distance_queries();

    const std::size_t M = g.uv.size();
    impl_->samplePoints.resize(std::size_t(K) * M);
    for (int k = 0; k < K; ++k)
        for (std::size_t i = 0; i < M; ++i) {
            const Vec3& p = g.positions[k][i];
            impl_->samplePoints[std::size_t(k) * M + i] = Kernel::Point_3(p.x(), p.y(), p.z());
        }
    SamplePointMap map{&impl_->samplePoints};
    impl_->sampleTree = std::make_unique<SampleTree>(boost::counting_iterator<std::size_t>(0),
                                                     boost::counting_iterator<std::size_t>(impl_->samplePoints.size()),
                                                     SampleTree::Splitter(), SampleTraits(map));
    impl_->sampleTree->build();  // built now so that concurrent searches only read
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

namespace {
// AABB-tree traversal collecting every grid triangle within REACH of a point: nodes are
// pruned by their box distance, so an almost empty ball visits few nodes.
struct BallCollector {
    Kernel::Point_3 c;
    double reach2;
    double radius;
    const std::vector<Kernel::Triangle_3>* triangles;
    const std::vector<double>* sag;
    std::size_t trianglesPerPatch;
    std::vector<std::pair<int, double>> lowerBounds;  // patch, lower bound on its distance
    bool go_further() const { return true; }
    template <class Primitive> void intersection(const Kernel::Point_3&, const Primitive& p) {
        const int k = int(std::size_t(p.id() - triangles->cbegin()) / trianglesPerPatch);
        const double d2 = CGAL::squared_distance(c, p.datum());
        if (d2 > reach2) return;
        const double lb = std::max(0.0, std::sqrt(d2) - (*sag)[k]);
        if (!(lb < radius)) return;
        for (auto& [kk, b] : lowerBounds)
            if (kk == k) {
                b = std::min(b, lb);
                return;
            }
        lowerBounds.emplace_back(k, lb);
    }
    template <class Node> bool do_intersect(const Kernel::Point_3&, const Node& node) const {
        const CGAL::Bbox_3& b = node.bbox();
        double d2 = 0;
        const double q[3] = {c.x(), c.y(), c.z()};
        for (int i = 0; i < 3; ++i) {
            const double d = std::max({b.min(i) - q[i], 0.0, q[i] - b.max(i)});
            d2 += d * d;
        }
        return d2 <= reach2;
    }
};
}  // namespace

std::vector<std::pair<double, int>> PatchBvh::nearCandidates(const Vec3& q, double radius) const {
    // Grid triangles within radius + maxSag can hide surface closer than RADIUS; a patch's
    // lower bound is its nearest such triangle's distance less its own sag.
    const double reach = radius + impl_->maxSag;
    BallCollector col{Kernel::Point_3(q.x(), q.y(), q.z()), reach * reach, radius, &impl_->gridTriangles,
                      &impl_->sag, grid_.triangles.size(), {}};
    impl_->gridTree.traversal(col.c, col);
    std::vector<std::pair<double, int>> out;
    out.reserve(col.lowerBounds.size());
    for (const auto& [k, lb] : col.lowerBounds) out.emplace_back(lb, k);
    std::sort(out.begin(), out.end());
    return out;
}

SurfaceHit PatchBvh::pointInside(const Vec3& q, double radius, const ClosestPointOptions& options) const {
    // Grid samples lie on the surface: if the nearest one is inside the ball, Newton on its
    // patch from there gives a point inside, near the nearest point of the surface.
    const Kernel::Point_3 c(q.x(), q.y(), q.z());
    SampleSearch search(*impl_->sampleTree, c, 1, 0, true, SampleDistance(SamplePointMap{&impl_->samplePoints}));
    if (search.begin() != search.end() && std::sqrt(search.begin()->second) < radius) {
        const int k = int(search.begin()->first / grid_.uv.size());
        PatchPoint pp = closestPointOnPatch(surface_, grid_, k, q, options);
        if (pp.distance < radius) {
            SurfaceHit h;
            h.patch = k;
            h.u = pp.u;
            h.v = pp.v;
            h.p = pp.p;
            h.distance = pp.distance;
            h.closestPointCalls = 1;
            h.newtonIterations = pp.iterations;
            h.candidates = 1;
            return h;
        }
    }
    return nearest(q, radius, options);
}

SurfaceHit PatchBvh::nearest(const Vec3& q, double radius, const ClosestPointOptions& options) const {
    SurfaceHit best;
    best.distance = radius;
    const auto cands = nearCandidates(q, radius);
    best.candidates = int(cands.size());
    ClosestPointOptions certify = options;
    certify.multiStart = std::max(options.multiStart, 4);
    for (const auto& [lb, k] : cands) {
        if (lb >= best.distance) break;  // sorted: no later patch can be closer
        PatchPoint pp = closestPointOnPatch(surface_, grid_, k, q, certify);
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
