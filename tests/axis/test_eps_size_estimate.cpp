// The eps-sampling size estimate (sampling/EpsSizeEstimate.h) against the sampling itself: the
// CLI refuses an eps whose estimate exceeds kEpsTriangleLimit, so the estimate must be near
// the real count where it can be checked, grow as eps^-2, and stay finite and fast where the
// sampling could never finish.
#include "AxisTestUtil.h"

#include "medialoop/mesh/ShapeGenerators.h"
#include "medialoop/pipeline/Pipeline.h"
#include "medialoop/sampling/EpsSizeEstimate.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <map>

using namespace axistest;

namespace {

TriMesh shapeMesh(const std::string& name) {
    if (name == "torus24x12") return makeTorus(3, 1, 24, 12);
    if (name == "cuboid") return makeCuboid(2, 1, 1);
    return loadControlMesh(asset(name + ".off")).mesh;
}

const AxisRun& axisOf(const std::string& name) {
    static std::map<std::string, AxisRun> runs;
    auto it = runs.find(name);
    if (it == runs.end()) it = runs.emplace(name, runAxis(shapeMesh(name), 3)).first;
    return it->second;
}

struct SizeCase {
    const char* shape;
    double eps;
};

class EpsSizeEstimateCase : public ::testing::TestWithParam<SizeCase> {};

TEST_P(EpsSizeEstimateCase, IsWithinAFactorTwoOfTheSampling) {
    const SizeCase c = GetParam();
    const AxisRun& run = axisOf(c.shape);
    for (EpsCriterion criterion : {EpsCriterion::Seed, EpsCriterion::Tight}) {
        EpsSamplingOptions o;
        o.eps = c.eps;
        o.criterion = criterion;
        const double estimate = estimateEpsTriangles(*run.surface, *run.lfs, o);
        const EpsSampling sampling = computeEpsSampling(*run.surface, *run.lfs, o);
        const double actual = double(sampling.triangles.size());
        std::printf("%s eps %.3g, %s criterion: estimate %.0f, sampling %.0f triangles (ratio %.2f), %ld "
                    "sub-triangles tested\n",
                    c.shape, c.eps, toString(criterion), estimate, actual, estimate / actual, sampling.subTriangles);
        EXPECT_LT(estimate, 2 * actual) << toString(criterion);
        EXPECT_GT(estimate, 0.5 * actual) << toString(criterion);
        // The budget the pipeline gives this sampling stops only runaway ones: 4x to spare here.
        EXPECT_LT(4.0 * double(sampling.subTriangles + sampling.discarded), 16 * estimate) << toString(criterion);
    }
}

INSTANTIATE_TEST_SUITE_P(Shapes, EpsSizeEstimateCase,
                         ::testing::Values(SizeCase{"cuboid", 0.5}, SizeCase{"cuboid", 0.2},
                                           SizeCase{"torus24x12", 0.2}, SizeCase{"eight400", 0.5},
                                           SizeCase{"hand480", 0.5}),
                         [](const ::testing::TestParamInfo<SizeCase>& info) {
                             return std::string(info.param.shape) + "_eps" +
                                    std::to_string(int(std::lround(info.param.eps * 100)));
                         });

// Halving eps quadruples the estimate (once the sampling is well below one triangle per
// patch); eps = 1e-6 and 1e-300 are answered in well under a second with finite counts far
// above the limit (the tau_mesh floor bounds them), not by running the sampling.
TEST(EpsSizeEstimate, GrowsAsEpsToTheMinusTwoAndIsFastAndFiniteForTinyEps) {
    const AxisRun& run = axisOf("eight400");
    EpsSamplingOptions o;
    o.eps = 0.01;
    const double at01 = estimateEpsTriangles(*run.surface, *run.lfs, o);
    o.eps = 0.005;
    const double at005 = estimateEpsTriangles(*run.surface, *run.lfs, o);
    EXPECT_NEAR(at005 / at01, 4.0, 0.4);
    for (double eps : {1e-6, 1e-300}) {
        o.eps = eps;
        const auto t0 = std::chrono::steady_clock::now();
        const double n = estimateEpsTriangles(*run.surface, *run.lfs, o);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        EXPECT_TRUE(std::isfinite(n)) << eps;
        EXPECT_GT(n, 1000 * kEpsTriangleLimit) << eps;
        EXPECT_LT(s, 1.0) << eps;
    }
}

}  // namespace

// The sub-triangle limit (EpsSamplingOptions::maxSubTriangles) counts over all patches and
// threads: a sampling that tests exactly N sub-triangles runs unchanged with the limit N and
// stops, with EpsSamplingTooLarge, with N - 1, whatever the order the patches ran in.
TEST(EpsSizeEstimate, TheSubTriangleLimitIsExactAndStopsWithItsError) {
    const AxisRun& run = axisOf("eight400");
    EpsSamplingOptions o;
    o.eps = 0.5;
    const EpsSampling free = computeEpsSampling(*run.surface, *run.lfs, o);
    ASSERT_GT(free.subTriangles, 1000);
    o.maxSubTriangles = free.subTriangles;
    const EpsSampling limited = computeEpsSampling(*run.surface, *run.lfs, o);
    EXPECT_EQ(limited.triangles, free.triangles);
    EXPECT_EQ(limited.subTriangles, free.subTriangles);
    o.maxSubTriangles = free.subTriangles - 1;
    try {
        computeEpsSampling(*run.surface, *run.lfs, o);
        ADD_FAILURE() << "no error one below the count";
    } catch (const EpsSamplingTooLarge& e) {
        EXPECT_EQ(e.limit, free.subTriangles - 1);
        EXPECT_NE(std::string(e.what()).find("lfs comes near 0"), std::string::npos) << e.what();
    }
    // The budget is 16x an estimate, at least 2e5: far above this sampling's count.
    EXPECT_EQ(epsSubTriangleBudget(100), 200000);
    EXPECT_EQ(epsSubTriangleBudget(1e6), 16000000);
    EXPECT_GT(epsSubTriangleBudget(std::numeric_limits<double>::infinity()), 1000000000000L);
}

// The pipeline stops a sampling at params.epsSubTriangleLimit and says so in its result.
TEST(EpsSizeEstimate, ThePipelineReportsTheLimit) {
    mltest::TempDir tmp;
    PipelineParams p;
    p.meshPath = asset("eight400.off");
    p.level = 3;
    p.cacheDir = tmp.str("cache");
    p.epsSubTriangleLimit = 100;
    const auto r = runPipeline(p, nullptr, {}, nullptr);
    EXPECT_TRUE(r->epsLimitReached);
    EXPECT_FALSE(r->eps);
    EXPECT_NE(r->error.find("limit of 100 sub-triangles"), std::string::npos) << r->error;
    EXPECT_TRUE(r->lfs) << "the stages before it stay";
    p.epsSubTriangleLimit = PipelineParams::kEpsLimitFromEstimate;
    const auto ok = runPipeline(p, r, {}, nullptr);
    EXPECT_TRUE(ok->error.empty()) << ok->error;
    EXPECT_FALSE(ok->epsLimitReached);
    ASSERT_TRUE(ok->eps);
    EXPECT_GT(ok->eps->subTriangles, 100);
}
