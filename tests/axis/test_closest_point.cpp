// Newton closest point on a patch and the global nearest-point query, against brute force
// over a level-256 tessellation of the patch.
#include "AxisTestUtil.h"
#include "medialoop/mesh/ShapeGenerators.h"

#include <gtest/gtest.h>

#include <random>

using namespace axistest;

namespace {

struct Dense {
    std::vector<Vec2> uv;
    std::vector<Vec3> pos;
};

Dense densePatch(const LimitSurface& s, int patch, int level) {
    Dense d;
    std::vector<Tri> tris;
    tessellateDomain(level, d.uv, tris);
    for (const Vec2& x : d.uv) d.pos.push_back(s.position(patch, x.x(), x.y()));
    return d;
}

double bruteDistance(const Dense& d, const Vec3& q) {
    double best = 1e300;
    for (const Vec3& p : d.pos) best = std::min(best, (p - q).norm());
    return best;
}

}  // namespace

TEST(ClosestPoint, MatchesBruteForceIncludingBeyondCornersAndEdges) {
    const ValidatedMesh vm = loadControlMesh(asset("hand480.off"));
    LimitSurface s(vm.mesh);
    PatchBvh bvh(s, 16);
    const double D = s.diameter();
    ClosestPointOptions o;
    o.tauMesh = 1e-6 * D;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> U(0, 1), N(-1, 1);
    int tested = 0, boundary = 0;
    for (int trial = 0; trial < 24; ++trial) {
        const int k = int(rng() % s.numPatches());
        const Dense dense = densePatch(s, k, 256);
        for (int j = 0; j < 10; ++j) {
            // Points near the patch, off it along the normal, and beyond its corners and edges.
            Vec2 uv(U(rng) * 1.6 - 0.3, U(rng) * 1.6 - 0.3);
            Vec2 inside = uv.cwiseMax(0.0);
            if (inside.sum() > 1) inside /= inside.sum();
            const SurfacePoint sp = s.evaluate(k, inside.x(), inside.y());
            const Vec3 q = sp.p + (uv - inside).norm() * (sp.du + sp.dv) * 0.5 + 0.05 * D * N(rng) * sp.normal() +
                           0.01 * D * Vec3(N(rng), N(rng), N(rng));
            const PatchPoint pp = closestPointOnPatch(s, bvh.grid(), k, q, o);
            const double brute = bruteDistance(dense, q);
            // Never farther than the best of the 33,153 dense samples (beyond round-off); and
            // since the result is a genuine surface point (checked next), never closer than
            // the true minimum.
            EXPECT_LE(pp.distance, brute + 1e-9 * D) << "patch " << k << " stop " << toString(pp.stop) << " it " << pp.iterations << " uv " << pp.u << "," << pp.v;
            EXPECT_LT((s.position(k, pp.u, pp.v) - pp.p).norm(), 1e-12 * D);
            EXPECT_GE(pp.u, 0);
            EXPECT_GE(pp.v, 0);
            EXPECT_LE(pp.u + pp.v, 1 + 1e-12);
            boundary += pp.stop == ClosestPointStop::Boundary;
            ++tested;
        }
    }
    std::printf("closest point: %d queries, %d ended on the patch boundary\n", tested, boundary);
    EXPECT_GT(boundary, 10);  // the query set really exercised the boundary handling
}

TEST(ClosestPoint, GlobalNearestMatchesBruteForceOverAllPatches) {
    const ValidatedMesh vm = loadControlMesh(asset("eight400.off"));
    LimitSurface s(vm.mesh);
    PatchBvh bvh(s, 16);
    const double D = s.diameter();
    Tessellation dense = tessellate(s, 24);
    std::vector<Vec3> pts;
    for (const auto& v : dense.vertices) pts.push_back(v.geom.p);
    PointIndex index(pts);
    ClosestPointOptions o;
    o.tauMesh = 1e-6 * D;
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> N(-0.6, 0.6);
    for (int i = 0; i < 200; ++i) {
        const Vec3 q = Vec3(N(rng), N(rng), N(rng)) * D;
        const double brute = index.nearestDistance(q);
        const SurfaceHit hit = bvh.nearest(q, 1.5 * brute + 1e-3 * D, o);
        ASSERT_GE(hit.patch, 0);
        EXPECT_LE(hit.distance, brute + 1e-9 * D);
        EXPECT_LT((s.position(hit.patch, hit.u, hit.v) - hit.p).norm(), 1e-12 * D);
        EXPECT_NEAR((hit.p - q).norm(), hit.distance, 1e-12 * D);
    }
}

// The BVH's per-patch bound (box and diagonal slabs of the patch points) never exceeds the
// true distance, for points near, inside and far from the surface, with both evaluators; and
// candidates(c, r) holds every patch that comes within r of c.
TEST(ClosestPoint, PatchLowerBoundNeverExceedsTheDistance) {
    const ValidatedMesh vm = loadControlMesh(asset("hand480.off"));
    for (auto evaluator : {LimitSurface::Evaluator::Bfr, LimitSurface::Evaluator::Exact}) {
        LimitSurface::Options so;
        so.evaluator = evaluator;
        LimitSurface s(vm.mesh, so);
        PatchBvh bvh(s, 16);
        const double D = s.diameter();
        std::mt19937 rng(7);
        std::uniform_int_distribution<int> patch(0, s.numPatches() - 1);
        std::normal_distribution<double> offset(0, 1);
        int positive = 0;
        for (int trial = 0; trial < 300; ++trial) {
            const int k = patch(rng);
            const Dense d = densePatch(s, k, 32);
            const double scale = std::pow(10.0, -3 + trial % 4) * D;  // 1e-3 D .. 1 D off the patch
            const Vec3 q = d.pos[trial % d.pos.size()] + scale * Vec3(offset(rng), offset(rng), offset(rng));
            const double lb = bvh.patchDistanceLowerBound(k, q), dist = bruteDistance(d, q);
            EXPECT_LE(lb, dist + 1e-9 * D) << "patch " << k << " trial " << trial;
            if (lb > 0.5 * dist) ++positive;
            const double r = 1.01 * dist;
            bool found = false;
            for (const auto& [b, kk] : bvh.candidates(q, r)) found = found || kk == k;
            EXPECT_TRUE(found) << "patch " << k << " missing from candidates at r = " << r / D << " D";
        }
        // Not a vacuous bound: at least a third of the queries get one above half the distance.
        EXPECT_GT(positive, 100) << LimitSurface::toString(evaluator);
    }
}
