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
