// Run B of the explorer's comparison (app/explorer/ComparisonSpec.h): the --compare-with
// grammar and its errors, the parameters B runs with, how A and B are described, and which
// runs pair up as A and B.
#include "ComparisonSpec.h"

#include "RunParameters.h"

#include "medialoop/base/Errors.h"

#include <gtest/gtest.h>

using namespace medialoop;
using explorer::ComparisonSpec;

namespace {

std::string errorOf(const std::string& spec) {
    try {
        explorer::parseComparisonSpec(spec);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(ComparisonSpec, ParsesEveryKeyAndRoundTrips) {
    const ComparisonSpec s =
        explorer::parseComparisonSpec("level=6,evaluator=exact,approx-level=3,method=poles,eps=0.25,criterion=seed");
    ASSERT_TRUE(s.level && s.evaluator && s.approxLevel && s.method && s.eps && s.criterion);
    EXPECT_EQ(*s.level, 6);
    EXPECT_EQ(*s.evaluator, LimitSurface::Evaluator::Exact);
    EXPECT_EQ(*s.approxLevel, 3);
    EXPECT_EQ(*s.method, MedialMethod::VoronoiPoles);
    EXPECT_EQ(*s.eps, 0.25);
    EXPECT_EQ(*s.criterion, EpsCriterion::Seed);
    EXPECT_TRUE(s.changesSampling());
    const ComparisonSpec again = explorer::parseComparisonSpec(explorer::toString(s));
    EXPECT_EQ(explorer::toString(again), explorer::toString(s));
    EXPECT_TRUE(explorer::parseComparisonSpec("").empty());
    EXPECT_FALSE(explorer::parseComparisonSpec("level=3").changesSampling());
}

TEST(ComparisonSpec, BadItemsNameTheKeyAndTheProblem) {
    EXPECT_NE(errorOf("level=0").find("--compare-with level: foot-point tessellation level l must be in [1, 128]"),
              std::string::npos)
        << errorOf("level=0");
    EXPECT_NE(errorOf("level=3x").find("not an integer"), std::string::npos);
    EXPECT_NE(errorOf("approx-level=11").find("approx-level"), std::string::npos);
    EXPECT_NE(errorOf("eps=0").find("(0, 1]"), std::string::npos);
    EXPECT_NE(errorOf("eps=nan").find("(0, 1]"), std::string::npos);
    EXPECT_NE(errorOf("method=voronoi").find("--compare-with method"), std::string::npos);
    EXPECT_NE(errorOf("evaluator=gregory").find("--compare-with evaluator"), std::string::npos);
    EXPECT_NE(errorOf("colour=red").find("unknown key"), std::string::npos);
    EXPECT_NE(errorOf("level").find("not KEY=VALUE"), std::string::npos);
    for (const char* s : {"level=0", "colour=red", "level"}) EXPECT_EQ(errorOf(s).find('\n'), std::string::npos);
}

TEST(ComparisonSpec, BRunsTheShownParametersWithTheSpecApplied) {
    PipelineParams a;
    a.meshPath = "m.off";
    a.level = 8;
    a.displayLevel = 6;
    a.computeRates = true;
    // Nothing set: the other evaluator, as the spike inspector's comparison always was.
    PipelineParams b = explorer::comparisonParams(a, {}, false);
    EXPECT_EQ(b.evaluator, LimitSurface::Evaluator::Exact);
    EXPECT_EQ(b.level, 8);
    EXPECT_FALSE(b.computeSampling) << "no eps-sampling for the EV panel and the lfs map";
    EXPECT_FALSE(b.computeRates);
    EXPECT_TRUE(explorer::comparisonParams(a, {}, true).computeSampling) << "side by side draws B's eps mesh";
    ComparisonSpec s;
    s.level = 4;
    b = explorer::comparisonParams(a, s, false);
    EXPECT_EQ(b.level, 4);
    EXPECT_EQ(b.evaluator, a.evaluator) << "a spec keeps what it does not name";
    EXPECT_EQ(explorer::describeDifference(a, b), "l = 8 | 4");
    EXPECT_EQ(explorer::describeDifference(a, a), "same parameters");
    EXPECT_TRUE(explorer::isComparisonOf(a, b));
    s.eps = 0.25;
    b = explorer::comparisonParams(a, s, false);
    EXPECT_TRUE(b.computeSampling) << "B's own eps needs its sampling";
    EXPECT_EQ(explorer::describeDifference(a, b), "l = 8 | 4, eps = 0.5 | 0.25");
    // Runs that are no comparison: another mesh, display level or foot-point grading.
    PipelineParams c = b;
    c.meshPath = "other.off";
    EXPECT_FALSE(explorer::isComparisonOf(a, c));
    c = b;
    c.displayLevel = 7;
    EXPECT_FALSE(explorer::isComparisonOf(a, c));
    c = b;
    c.singularRings = 2;
    EXPECT_FALSE(explorer::isComparisonOf(a, c));
    EXPECT_NE(explorer::describeRun(a).find("l = 8, bfr, a = 6, smooth"), std::string::npos) << explorer::describeRun(a);
}
