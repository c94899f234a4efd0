// Seed Fig. 5.4: the lfs at the level-4 tessellation vertices converges as the foot-point
// level grows; reference: the MA at level 16.
#include "AxisTestUtil.h"

#include <gtest/gtest.h>

using namespace axistest;

class LfsConvergence : public ::testing::TestWithParam<const char*> {};

TEST_P(LfsConvergence, RmseDecreasesWithLevel) {
    const ValidatedMesh vm = loadControlMesh(asset(GetParam()));
    LimitSurface s(vm.mesh);
    PatchBvh bvh(s, 16);
    const double D = s.diameter();
    const Tessellation probe = tessellate(s, 4);
    std::vector<Vec3> q;
    for (const auto& v : probe.vertices) q.push_back(v.geom.p);
    auto lfsAt = [&](int level) {
        const Tessellation foot = tessellate(s, level);
        const MedialSpheres sp = computeMedialSpheres(s, bvh, foot, {});
        const MedialAxis axis = buildMedialAxis(foot, sp);
        return LfsOracle(axis).lfs(q);
    };
    const std::vector<double> ref = lfsAt(16);
    std::vector<double> rmse;
    for (int level : {4, 8, 12}) {
        const std::vector<double> l = lfsAt(level);
        double sum = 0;
        for (std::size_t i = 0; i < q.size(); ++i) sum += std::pow((l[i] - ref[i]) / D, 2);
        rmse.push_back(std::sqrt(sum / q.size()));
        std::printf("%s: lfs RMSE at l=%d vs l=16: %.3e D\n", GetParam(), level, rmse.back());
    }
    EXPECT_GT(rmse[0], rmse[1]);
    EXPECT_GT(rmse[1], rmse[2]);
    EXPECT_LT(rmse[2], 1e-3);
}

INSTANTIATE_TEST_SUITE_P(CgalMeshes, LfsConvergence, ::testing::Values("eight400.off", "bunny440.off"));
