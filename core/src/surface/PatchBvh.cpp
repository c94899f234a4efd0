#include "medialoop/surface/PatchBvh.h"
#include "base/CgalKernel.h"
#include "medialoop/surface/Tessellation.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/squared_distance_3.h>
#include <Eigen/LU>
#include <boost/iterator/counting_iterator.hpp>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>

namespace medialoop {
namespace {
using cgal::Kernel;

struct PatchBox {
    Kernel::Iso_cuboid_3 box;
    int patch;
};

// AABB-tree primitive over a patch box; the box is its own datum.
struct PatchBoxPrimitive {
    using Id = int;
    using Point = Kernel::Point_3;
    using Datum = Kernel::Iso_cuboid_3;
    PatchBoxPrimitive() = default;
    explicit PatchBoxPrimitive(std::vector<PatchBox>::const_iterator it) : box_(it->box), id_(it->patch) {}
    const Datum& datum() const { return box_; }
    Id id() const { return id_; }
    Point reference_point() const { return box_.min(); }
private:
    Datum box_;
    Id id_ = -1;
};

using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, PatchBoxPrimitive>>;

// The patch points' slabs along the 10 diagonal directions of a 26-DOP (the box gives the
// axes): 20 half-spaces n.x <= d that contain every patch point, so their convex hull, and so
// the patch (each evaluator's patch lies in the hull of its patch points). A superset of the
// hull the seed uses (ch. 3.2): every bound and candidate set stays valid, a little looser,
// for 20 dot products per point instead of a 3D convex hull per patch (8 of armadillo's 11 s
// of limit surface).
constexpr int kDiagonals = 10;
const std::array<Vec3, kDiagonals>& diagonalDirections() {
    static const std::array<Vec3, kDiagonals> d = [] {
        const double f = 1 / std::sqrt(2.0), b = 1 / std::sqrt(3.0);
        return std::array<Vec3, kDiagonals>{Vec3(f, f, 0), Vec3(f, -f, 0), Vec3(f, 0, f), Vec3(f, 0, -f),
                                            Vec3(0, f, f), Vec3(0, f, -f), Vec3(b, b, b),  Vec3(b, b, -b),
                                            Vec3(b, -b, b), Vec3(-b, b, b)};
    }();
    return d;
}
struct SlabBounds {
    std::array<double, kDiagonals> lo, hi;  // min and max of n.p over the patch points
};


// A coarser level of a patch's bound hierarchy: the patch's piecewise-linear interpolant over
// the domain tessellation of LEVEL (a divisor of l', so that its vertices are grid samples and
// every grid triangle lies inside one of its triangles).
struct CoarseLevel {
    int level = 1;
    std::vector<int> vertices;  // grid sample index of each coarse vertex
    std::vector<Tri> triangles;  // over coarse vertex indices
    // Per triangle, the triangles of the next finer level (or of the grid, after the finest
    // coarse level) that tile it: the regions a descent visits below it.
    std::vector<std::vector<int>> children;
};

// Best-first queue entry: a lower bound on patch K's distance from the query, from the bound
// of STAGE (0 surface box, 1 coarsest level, the last: the grid itself, see finalBound).
struct PendingPatch {
    double lb;
    int patch;
    int stage;
    bool operator>(const PendingPatch& o) const {
        return lb != o.lb ? lb > o.lb : (patch != o.patch ? patch > o.patch : stage > o.stage);
    }
};

// Plain double arithmetic: a bound's round-off is far below the 1e-9 D every sag carries, and
// the filtered predicates of Epick cost a third of a certification.
using PlainKernel = CGAL::Simple_cartesian<double>;
double triangleSquaredDistance(const PlainKernel::Point_3& q, const Vec3& a, const Vec3& b, const Vec3& c) {
    return CGAL::squared_distance(q, PlainKernel::Triangle_3({a.x(), a.y(), a.z()}, {b.x(), b.y(), b.z()},
                                                             {c.x(), c.y(), c.z()}));
}

// A region's surface between two parallel planes: n.x in [lo, hi] for its coarse triangle's
// unit normal n. A region bulging away from the query is no nearer than the plane, with no
// sag to subtract, and one dot product says so.
struct Slab {
    Vec3 n = Vec3::Zero();  // zero for a degenerate triangle: no bound
    Vec3 origin = Vec3::Zero();  // the triangle's first corner: offsets stay translation-invariant
    double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
    double bound(const Vec3& q) const {
        const double t = n.dot(q - origin);
        return std::max({0.0, lo - t, t - hi});
    }
};

}  // namespace

struct PatchBvh::Impl {
    std::vector<PatchBox> boxes;
    std::vector<SlabBounds> slabs;
    Tree tree;
    // Certification bounds, tightening from level to level: d(q, patch k) >= d(q, box of its
    // grid samples grown by sag[k]) and, region by region, >= d(q, interpolant at each level) -
    // the region's sag (and >= its slab distance). Most patches of a near-conforming sphere are
    // decided by the box or the one-triangle level, so a certification no longer measures every
    // grid triangle of the surface.
    std::vector<PatchBox> surfaceBoxes;
    Tree surfaceTree;
    std::vector<std::vector<CoarseLevel>> coarse;  // per sample domain, coarsest first
    // Per patch, per coarse triangle (levels one after the other, from regionOffset of its
    // domain): the sag of the region it tiles alone, which the descent prunes with; flat
    // regions of a curved patch get their own, smaller sag.
    std::vector<std::vector<double>> regionSag;
    std::vector<std::vector<int>> regionOffset;    // per sample domain, per coarse level
    // Per region, the range of the signed distance of its surface from its coarse triangle's
    // plane: a region bulging away from the query is no nearer than the plane, with no sag to
    // subtract, and one dot product says so.
    std::vector<std::vector<Slab>> regionSlab;
    std::vector<double> sag;                       // of the grid itself
    // One grid sample per patch (nearest the domain centre) in a kd-tree: a surface point
    // inside a ball that is far from empty, without deciding every patch in it.
    std::vector<Kernel::Point_3> patchCentres;
    std::unique_ptr<cgal::IndexedTree> centreTree;

    // Lower bound on the distance from Q to patch K from its coarsest level (stage 1; the patch
    // has coarse levels).
    double coarsestBound(const PatchSampleGrid& g, int k, const Kernel::Point_3& query) const {
        const PlainKernel::Point_3 q(query.x(), query.y(), query.z());
        const auto& P = g.positions[k];
        const CoarseLevel& c = coarse[g.patchDomain[k]].front();
        const Vec3 qv(query.x(), query.y(), query.z());
        double lb = std::numeric_limits<double>::infinity();
        for (std::size_t t = 0; t < c.triangles.size(); ++t) {
            const Vec3 &A = P[c.vertices[c.triangles[t][0]]], &B = P[c.vertices[c.triangles[t][1]]], &C = P[c.vertices[c.triangles[t][2]]];
            lb = std::min(lb, std::max(regionSlab[k][t].bound(qv),
                                       std::sqrt(triangleSquaredDistance(q, A, B, C)) - regionSag[k][t]));
        }
        return std::max(0.0, lb);
    }
    int finalStage(const PatchSampleGrid& g, int k) const { return int(coarse[g.patchDomain[k]].size()) + 1; }

    // The final stage's bound, min over grid triangles of d(Q, triangle) - sag, found by descending
    // the coarse levels region by region: a region's coarse bound never exceeds the bound of a
    // grid triangle inside it (which lies within the level's sag of the coarse triangle tiling
    // it), so a region at THRESHOLD or beyond, or beyond the smallest bound found so far, is
    // skipped. The full minimum when that is below THRESHOLD, else THRESHOLD; the patch search
    // discards those either way, so it pops the same patches in the same order as with a full
    // measurement, for a sixth of the triangles (hand480, l = 8). (Depth first: a best-first
    // heap measured fewer triangles and ran slower.)
    double finalBound(const PatchSampleGrid& g, int k, const Kernel::Point_3& query, double threshold) const {
        const PlainKernel::Point_3 q(query.x(), query.y(), query.z());
        const auto& P = g.positions[k];
        const auto& levels = coarse[g.patchDomain[k]];
        const auto& grid = g.domain(k).triangles;
        const int L = int(levels.size());
        const Vec3 qv(query.x(), query.y(), query.z());
        double best = threshold;
        auto gridBound = [&](int t) {
            const Tri& tri = grid[t];
            return std::sqrt(triangleSquaredDistance(q, P[tri[0]], P[tri[1]], P[tri[2]])) - sag[k];
        };
        if (L == 0) {
            for (int t = 0; t < int(grid.size()); ++t) best = std::min(best, gridBound(t));
            return std::max(0.0, best);
        }
        // Depth first over (level, triangle); the grid's triangles are level L.
        thread_local std::vector<std::pair<int, int>> stack;  // no allocation per query
        stack.clear();
        for (int t = 0; t < int(levels[0].triangles.size()); ++t) stack.emplace_back(0, t);
        while (!stack.empty()) {
            const auto [l, t] = stack.back();
            stack.pop_back();
            const CoarseLevel& c = levels[l];
            const Tri& tri = c.triangles[t];
            const Vec3 &A = P[c.vertices[tri[0]]], &B = P[c.vertices[tri[1]]], &C = P[c.vertices[tri[2]]];
            const int region = regionOffset[g.patchDomain[k]][l] + t;
            if (!(regionSlab[k][region].bound(qv) < best)) continue;
            if (!(std::sqrt(triangleSquaredDistance(q, A, B, C)) - regionSag[k][region] < best)) continue;
            for (int child : c.children[t]) {
                if (l + 1 < L) {
                    stack.emplace_back(l + 1, child);
                } else {
                    best = std::min(best, gridBound(child));
                }
            }
        }
        return std::max(0.0, best);
    }
};

PatchBvh::~PatchBvh() = default;

PatchBvh::PatchBvh(const LimitSurface& surface, int startLevel, const ProgressCallback& progress,
                   const CancelToken* cancel)
    : surface_(surface), grid_(buildPatchSampleGrid(surface, startLevel, progress, cancel)),
      impl_(std::make_unique<Impl>()) {
    const int K = surface.numPatches();
    const double pad = 1e-9 * surface.diameter();
    impl_->slabs.resize(K);
    impl_->boxes.resize(K);
    const auto& dirs = diagonalDirections();
    tbb::parallel_for(0, K, [&](int k) {
        const PatchInfo& info = surface.patch(k);
        Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
        SlabBounds& sb = impl_->slabs[k];
        sb.lo.fill(std::numeric_limits<double>::infinity());
        sb.hi.fill(-std::numeric_limits<double>::infinity());
        for (const Vec3& p : info.patchPoints) {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
            for (int i = 0; i < kDiagonals; ++i) {
                const double t = dirs[i].dot(p);
                sb.lo[i] = std::min(sb.lo[i], t);
                sb.hi[i] = std::max(sb.hi[i], t);
            }
        }
        lo.array() -= pad;
        hi.array() += pad;
        for (int i = 0; i < kDiagonals; ++i) sb.lo[i] -= pad, sb.hi[i] += pad;
        impl_->boxes[k] = {Kernel::Iso_cuboid_3(lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z()), k};
    });
    impl_->tree.insert(impl_->boxes.cbegin(), impl_->boxes.cend());
    impl_->tree.build();

    // Sag of each patch off its grid, measured at the grid triangles' centroids and edge
    // midpoints; doubled for what the probes miss between them.
    const auto& g = grid_;
    impl_->sag.assign(K, 0.0);
    tbb::parallel_for(0, K, [&](int k) {
        const SampleDomain& dom = g.domain(k);
        const auto& P = g.positions[k];
        double sag = 0;
        for (const Tri& tri : dom.triangles) {
            const Vec3 a = P[tri[0]], b = P[tri[1]], c = P[tri[2]];
            const Vec2 ua = dom.uv[tri[0]], ub = dom.uv[tri[1]], uc = dom.uv[tri[2]];
            const Vec2 probes[4] = {(ua + ub + uc) / 3, (ua + ub) / 2, (ub + uc) / 2, (uc + ua) / 2};
            const Vec3 lin[4] = {(a + b + c) / 3, (a + b) / 2, (b + c) / 2, (c + a) / 2};
            for (int i = 0; i < 4; ++i)
                sag = std::max(sag, (surface.position(k, probes[i].x(), probes[i].y()) - lin[i]).norm());
        }
        impl_->sag[k] = 2 * sag + 1e-9 * surface.diameter();
    });
    buildCertificationBounds();

}

void PatchBvh::buildCertificationBounds() {
    const auto& g = grid_;
    const int K = surface_.numPatches();
    // Per sample domain, its coarser levels: the chain below its level (l' halved, or divided
    // by its smallest factor, down to one triangle per patch), so that each stage's bound costs
    // a fraction of the next one's.
    impl_->coarse.resize(g.domains.size());
    std::vector<std::vector<std::vector<std::pair<int, Vec3>>>> where(g.domains.size());
    for (std::size_t di = 0; di < g.domains.size(); ++di) {
        const SampleDomain& dom = g.domains[di];
        for (int L : startLevelChain(dom.level)) {
            if (L >= dom.level) break;
            CoarseLevel c;
            c.level = L;
            std::vector<Vec2> uv;
            tessellateDomain(L, uv, c.triangles);
            for (const Vec2& x : uv) {
                int best = 0;
                for (int i = 1; i < int(dom.uv.size()); ++i)
                    if ((dom.uv[i] - x).squaredNorm() < (dom.uv[best] - x).squaredNorm()) best = i;
                c.vertices.push_back(best);
            }
            // Each grid sample's coarse triangle and barycentric weights.
            std::vector<std::pair<int, Vec3>> at(dom.uv.size(), {-1, Vec3::Zero()});
            for (std::size_t i = 0; i < dom.uv.size(); ++i) {
                double bestOut = std::numeric_limits<double>::infinity();
                for (int t = 0; t < int(c.triangles.size()); ++t) {
                    const Vec2 a = dom.uv[c.vertices[c.triangles[t][0]]], b = dom.uv[c.vertices[c.triangles[t][1]]],
                               d = dom.uv[c.vertices[c.triangles[t][2]]];
                    Eigen::Matrix2d A;
                    A << b - a, d - a;
                    const Vec2 w = A.inverse() * (dom.uv[i] - a);
                    const Vec3 bary(1 - w.x() - w.y(), w.x(), w.y());
                    const double out = -std::min(0.0, bary.minCoeff());
                    if (out < bestOut) bestOut = out, at[i] = {t, bary};
                }
            }
            impl_->coarse[di].push_back(std::move(c));
            where[di].push_back(std::move(at));
        }
        // Each finer triangle (coarse, then the grid's) under the coarser triangle holding its
        // centroid: the levels divide one another, so it lies wholly inside it.
        auto& levels = impl_->coarse[di];
        for (std::size_t l = 0; l < levels.size(); ++l) {
            CoarseLevel& parent = levels[l];
            parent.children.assign(parent.triangles.size(), {});
            const bool toGrid = l + 1 == levels.size();
            const std::vector<Tri>& fine = toGrid ? dom.triangles : levels[l + 1].triangles;
            auto fineUv = [&](int v) { return toGrid ? dom.uv[v] : dom.uv[levels[l + 1].vertices[v]]; };
            for (int f = 0; f < int(fine.size()); ++f) {
                const Vec2 x = (fineUv(fine[f][0]) + fineUv(fine[f][1]) + fineUv(fine[f][2])) / 3;
                int bestT = 0;
                double bestOut = std::numeric_limits<double>::infinity();
                for (int t = 0; t < int(parent.triangles.size()); ++t) {
                    const Vec2 a = dom.uv[parent.vertices[parent.triangles[t][0]]],
                               b = dom.uv[parent.vertices[parent.triangles[t][1]]],
                               d = dom.uv[parent.vertices[parent.triangles[t][2]]];
                    Eigen::Matrix2d A;
                    A << b - a, d - a;
                    const Vec2 w = A.inverse() * (x - a);
                    const double out = -std::min({0.0, 1 - w.x() - w.y(), w.x(), w.y()});
                    if (out < bestOut) bestOut = out, bestT = t;
                }
                parent.children[bestT].push_back(f);
            }
        }
    }
    // Region sags: the grid interpolant minus a coarse level's is linear on every grid triangle,
    // so over a region its largest norm is at a vertex of the grid triangles it holds (at a vertex
    // shared with a neighbouring region both interpolants agree); the surface adds the grid's
    // own sag.
    std::vector<std::vector<std::vector<int>>> gridAncestor(g.domains.size());  // per domain, level, grid triangle
    impl_->regionOffset.assign(g.domains.size(), {});
    std::vector<int> regionCount(g.domains.size(), 0);
    for (std::size_t di = 0; di < g.domains.size(); ++di) {
        const auto& levels = impl_->coarse[di];
        const int L = int(levels.size());
        gridAncestor[di].assign(L, std::vector<int>(g.domains[di].triangles.size(), -1));
        for (int l = 0; l < L; ++l) {
            impl_->regionOffset[di].push_back(regionCount[di]);
            regionCount[di] += int(levels[l].triangles.size());
            for (int t = 0; t < int(levels[l].triangles.size()); ++t) {
                std::vector<std::pair<int, int>> todo{{l, t}};
                while (!todo.empty()) {
                    const auto [ll, tt] = todo.back();
                    todo.pop_back();
                    for (int child : levels[ll].children[tt]) {
                        if (ll + 1 < L) todo.emplace_back(ll + 1, child);
                        else gridAncestor[di][l][child] = t;
                    }
                }
            }
        }
    }
    impl_->regionSag.assign(K, {});
    impl_->regionSlab.assign(K, {});
    tbb::parallel_for(0, K, [&](int k) {
        const int di = g.patchDomain[k];
        const auto& P = g.positions[k];
        const SampleDomain& dom = g.domains[di];
        std::vector<double>& rs = impl_->regionSag[k];
        rs.assign(regionCount[di], 0.0);
        std::vector<double> dev(P.size());
        for (std::size_t l = 0; l < impl_->coarse[di].size(); ++l) {
            const CoarseLevel& c = impl_->coarse[di][l];
            for (std::size_t i = 0; i < P.size(); ++i) {
                const Tri& t = c.triangles[where[di][l][i].first];
                const Vec3& w = where[di][l][i].second;
                dev[i] = (P[i] - (w[0] * P[c.vertices[t[0]]] + w[1] * P[c.vertices[t[1]]] + w[2] * P[c.vertices[t[2]]])).norm();
            }
            const int off = impl_->regionOffset[di][l];
            for (std::size_t gt = 0; gt < dom.triangles.size(); ++gt) {
                double& r = rs[off + gridAncestor[di][l][gt]];
                for (int v : dom.triangles[gt]) r = std::max(r, dev[v]);
            }
            for (std::size_t t = 0; t < c.triangles.size(); ++t) rs[off + t] += impl_->sag[k] + 1e-9 * surface_.diameter();
        }
        // Slabs: the grid vertices of each region about its triangle's plane (the grid
        // interpolant over the region lies in their hull), widened by the grid's sag.
        std::vector<Slab>& slabs = impl_->regionSlab[k];
        slabs.assign(regionCount[di], Slab{});
        for (std::size_t l = 0; l < impl_->coarse[di].size(); ++l) {
            const CoarseLevel& c = impl_->coarse[di][l];
            const int off = impl_->regionOffset[di][l];
            for (std::size_t t = 0; t < c.triangles.size(); ++t) {
                const Vec3 &A = P[c.vertices[c.triangles[t][0]]], &B = P[c.vertices[c.triangles[t][1]]], &C = P[c.vertices[c.triangles[t][2]]];
                const Vec3 n = (B - A).cross(C - A);
                if (n.norm() > 0) slabs[off + t].n = n.normalized();
                slabs[off + t].origin = A;
            }
            for (std::size_t gt = 0; gt < dom.triangles.size(); ++gt) {
                Slab& sl = slabs[off + gridAncestor[di][l][gt]];
                for (int v : dom.triangles[gt]) {
                    const double h = sl.n.dot(P[v] - sl.origin);
                    sl.lo = std::min(sl.lo, h);
                    sl.hi = std::max(sl.hi, h);
                }
            }
            // The grid's sag, and the dot products' round-off.
            const double margin = impl_->sag[k] + 1e-9 * surface_.diameter();
            for (std::size_t t = 0; t < c.triangles.size(); ++t) {
                Slab& sl = slabs[off + t];
                if (sl.n.isZero()) sl.lo = -std::numeric_limits<double>::infinity(), sl.hi = std::numeric_limits<double>::infinity();
                else sl.lo -= margin, sl.hi += margin;
            }
        }
    });
    // The surface of patch k lies in the box of its grid samples grown by its sag.
    impl_->surfaceBoxes.resize(K);
    for (int k = 0; k < K; ++k) {
        Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
        for (const Vec3& p : g.positions[k]) {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
        lo.array() -= impl_->sag[k];
        hi.array() += impl_->sag[k];
        impl_->surfaceBoxes[k] = {Kernel::Iso_cuboid_3(lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z()), k};
    }
    impl_->surfaceTree.insert(impl_->surfaceBoxes.cbegin(), impl_->surfaceBoxes.cend());
    impl_->surfaceTree.build();

    std::vector<int> centreSample(g.domains.size(), 0);
    for (std::size_t di = 0; di < g.domains.size(); ++di) {
        const auto& uv = g.domains[di].uv;
        for (int i = 1; i < int(uv.size()); ++i)
            if ((uv[i] - Vec2(1, 1) / 3).squaredNorm() < (uv[centreSample[di]] - Vec2(1, 1) / 3).squaredNorm())
                centreSample[di] = i;
    }
    for (int k = 0; k < K; ++k) impl_->patchCentres.push_back(cgal::toPoint(g.positions[k][centreSample[g.patchDomain[k]]]));
    impl_->centreTree = std::make_unique<cgal::IndexedTree>(
        boost::counting_iterator<std::size_t>(0), boost::counting_iterator<std::size_t>(impl_->patchCentres.size()),
        cgal::IndexedTree::Splitter(), cgal::IndexedTraits(cgal::IndexedPointMap{&impl_->patchCentres}));
    impl_->centreTree->build();  // built now so that concurrent searches only read
}

double PatchBvh::patchDistanceLowerBound(int k, const Vec3& q) const {
    // For an intersection of half-spaces the largest signed plane distance never exceeds the
    // true distance.
    const SlabBounds& sb = impl_->slabs[k];
    const auto& dirs = diagonalDirections();
    double lb = 0;
    for (int i = 0; i < kDiagonals; ++i) {
        const double t = dirs[i].dot(q);
        lb = std::max({lb, t - sb.hi[i], sb.lo[i] - t});
    }
    const auto& box = impl_->boxes[k].box;
    double bx = 0;
    for (int c = 0; c < 3; ++c) {
        double d = std::max({box.min()[c] - q[c], 0.0, q[c] - box.max()[c]});
        bx += d * d;
    }
    return std::max(lb, std::sqrt(bx));
}

namespace {
double boxDistance2(const Vec3& q, const double* lo, const double* hi) {
    double d2 = 0;
    for (int i = 0; i < 3; ++i) {
        const double d = std::max({lo[i] - q[i], 0.0, q[i] - hi[i]});
        d2 += d * d;
    }
    return d2;
}

// Patch-box tree traversal in plain doubles (CGAL's ball-box test runs filtered exact
// predicates, a few percent of the sphere search for a set the lower bounds filter anyway):
// the ids of the boxes within RADIUS of Q.
struct BoxCollector {
    Vec3 q;
    double radius;
    std::vector<int>& out;
    bool go_further() const { return true; }
    template <class Primitive> void intersection(const Kernel::Point_3&, const Primitive& p) {
        const auto& box = p.datum();
        const double lo[3] = {box.xmin(), box.ymin(), box.zmin()}, hi[3] = {box.xmax(), box.ymax(), box.zmax()};
        if (boxDistance2(q, lo, hi) <= radius * radius) out.push_back(p.id());
    }
    template <class Node> bool do_intersect(const Kernel::Point_3&, const Node& node) const {
        const CGAL::Bbox_3& b = node.bbox();
        const double lo[3] = {b.xmin(), b.ymin(), b.zmin()}, hi[3] = {b.xmax(), b.ymax(), b.zmax()};
        return boxDistance2(q, lo, hi) <= radius * radius;
    }
};
}  // namespace

std::vector<std::pair<double, int>> PatchBvh::candidates(const Vec3& c, double r) const {
    std::vector<int> ids;
    BoxCollector collect{c, r, ids};
    if (impl_->tree.size() > 0) impl_->tree.traversal(cgal::toPoint(c), collect);
    std::vector<std::pair<double, int>> out;
    out.reserve(ids.size());
    for (int k : ids) {
        const double lb = patchDistanceLowerBound(k, c);
        if (lb <= r) out.emplace_back(lb, k);
    }
    std::sort(out.begin(), out.end());
    return out;
}

namespace {
// Surface-box tree traversal in plain doubles: nodes and patch boxes farther than RADIUS are
// pruned; the survivors get their first interpolant bound at once (most patches of a
// near-conforming ball are decided there, so they never enter the queue).
template <class Impl>
struct BallCollector {
    const Impl& impl;
    const PatchSampleGrid& grid;
    Vec3 q;
    Kernel::Point_3 c;
    double radius;
    std::vector<PendingPatch>& out;
    bool go_further() const { return true; }
    template <class Primitive> void intersection(const Kernel::Point_3&, const Primitive& p) {
        const auto& box = p.datum();
        const double lo[3] = {box.xmin(), box.ymin(), box.zmin()}, hi[3] = {box.xmax(), box.ymax(), box.zmax()};
        const double lbBox = std::sqrt(boxDistance2(q, lo, hi));
        if (!(lbBox < radius)) return;
        const int k = p.id();
        const int stage = impl.finalStage(grid, k) > 1 ? 1 : 0;
        const double lb = stage ? std::max(lbBox, impl.coarsestBound(grid, k, c)) : lbBox;
        if (lb < radius) out.push_back({lb, k, stage});
    }
    template <class Node> bool do_intersect(const Kernel::Point_3&, const Node& node) const {
        const CGAL::Bbox_3& b = node.bbox();
        const double lo[3] = {b.xmin(), b.ymin(), b.zmin()}, hi[3] = {b.xmax(), b.ymax(), b.zmax()};
        return boxDistance2(q, lo, hi) < radius * radius;
    }
};
}  // namespace

SurfaceHit PatchBvh::search(const Vec3& q, double radius, const ClosestPointOptions& options, bool firstInside) const {
    // Best-first branch and bound over the patches: pop the smallest lower bound; tighten it
    // to the next stage's, or at the last stage run the closest-point search on the patch.
    SurfaceHit best;
    best.distance = radius;
    const Kernel::Point_3 c(q.x(), q.y(), q.z());
    std::vector<PendingPatch> heap;
    BallCollector<Impl> collect{*impl_, grid_, q, c, radius, heap};
    if (impl_->surfaceTree.size() > 0) impl_->surfaceTree.traversal(c, collect);
    const auto later = std::greater<PendingPatch>();
    std::make_heap(heap.begin(), heap.end(), later);
    ClosestPointOptions certify = options;
    certify.multiStart = std::max(options.multiStart, 4);
    while (!heap.empty()) {
        std::pop_heap(heap.begin(), heap.end(), later);
        const PendingPatch top = heap.back();
        heap.pop_back();
        if (top.lb >= best.distance) break;  // no patch left can be closer
        const int last = impl_->finalStage(grid_, top.patch);
        if (top.stage < last) {
            // The intermediate stages' bounds never exceed the final one, so jumping to it pops
            // the patches for the closest-point search in the same order.
            const double lb = std::max(top.lb, impl_->finalBound(grid_, top.patch, c, best.distance));
            if (lb < best.distance) {
                heap.push_back({lb, top.patch, last});
                std::push_heap(heap.begin(), heap.end(), later);
            }
            continue;
        }
        ++best.candidates;
        PatchPoint pp = closestPointOnPatch(surface_, grid_, top.patch, q, certify);
        ++best.closestPointCalls;
        best.newtonIterations += pp.iterations;
        if (pp.distance < best.distance) {
            best.patch = top.patch;
            best.u = pp.u;
            best.v = pp.v;
            best.p = pp.p;
            best.distance = pp.distance;
            if (firstInside || (options.stopBelow > 0 && pp.distance < options.stopBelow)) break;
        }
    }
    return best;
}

SurfaceHit PatchBvh::pointInside(const Vec3& q, double radius, const ClosestPointOptions& options) const {
    // While the ball is far from empty the patch of the nearest patch centre holds a point
    // inside, near the nearest point of the surface; else the first patch, in order of its
    // lower bound, with a point inside.
    const cgal::Point c = cgal::toPoint(q);
    cgal::IndexedSearch nn(*impl_->centreTree, c, 1, 0, true, cgal::IndexedDistance(cgal::IndexedPointMap{&impl_->patchCentres}));
    if (nn.begin() != nn.end() && std::sqrt(nn.begin()->second) < radius) {
        const int k = int(nn.begin()->first);
        const PatchPoint pp = closestPointOnPatch(surface_, grid_, k, q, options);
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
    return search(q, radius, options, true);
}

SurfaceHit PatchBvh::nearest(const Vec3& q, double radius, const ClosestPointOptions& options) const {
    return search(q, radius, options, false);
}

}  // namespace medialoop
