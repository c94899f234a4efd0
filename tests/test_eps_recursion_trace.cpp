// The replay of a patch's eps-recursion (sampling/EpsRecursionTrace.h) checked against the
// sampling it records and against the criteria: on the 24 x 12 torus, for both criteria, the
// leaves of every patch's recursion tile its (u, v) domain, accepted sub-triangles pass their
// criterion and split ones fail both (re-evaluated here), the tree has 1 + 3 splits leaves,
// and over all patches the counts and each patch's interior samples are computeEpsSampling's.
#include "axis/AxisTestUtil.h"
#include "medialoop/sampling/EpsRecursionTrace.h"
#include "medialoop/base/Errors.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <set>
#include <utility>

using namespace axistest;

namespace {

const AxisRun& torusAxis() { return sharedAxis("torus24x12", 3); }

double area(const EpsRecursionStep& s) {
    const Vec2 e1 = s.b - s.a, e2 = s.c - s.a;
    return 0.5 * std::abs(e1.x() * e2.y() - e1.y() * e2.x());
}

bool interior(const Vec2& uv) { return uv.x() > 0 && uv.y() > 0 && uv.x() + uv.y() < 1; }

class EpsRecursionTrace_ : public ::testing::TestWithParam<EpsCriterion> {};

TEST_P(EpsRecursionTrace_, LeavesTileThePatchAndPassTheirCriterion) {
    const AxisRun& run = torusAxis();
    EpsSamplingOptions o;
    o.eps = 0.5;
    o.criterion = GetParam();
    const EpsSampling sampling = computeEpsSampling(*run.surface, *run.lfs, o);
    // Interior samples of each patch in the sampling.
    std::map<int, std::set<std::pair<double, double>>> interiorOf;
    for (const EpsSample& s : sampling.samples)
        if (interior(Vec2(s.u, s.v))) interiorOf[s.patch].insert({s.u, s.v});

    long tested = 0, discarded = 0, capped = 0, unproven = 0, splits = 0, accepted = 0;
    int checked = 0;
    for (int k = 0; k < run.surface->numPatches(); ++k) {
        SCOPED_TRACE("patch " + std::to_string(k));
        const EpsRecursionTrace t = traceEpsRecursion(*run.surface, *run.lfs, o, k);
        ASSERT_FALSE(t.steps.empty());
        EXPECT_EQ(t.patch, k);
        EXPECT_EQ(t.steps.front().depth, 0);
        double leafArea = 0;
        long patchSplits = 0, leaves = 0;
        for (std::size_t i = 0; i < t.steps.size(); ++i) {
            const EpsRecursionStep& s = t.steps[i];
            if (s.outcome != EpsOutcome::Discarded) ++tested;
            switch (s.outcome) {
                case EpsOutcome::Discarded: ++discarded; break;
                case EpsOutcome::DepthCapped: ++capped; break;
                case EpsOutcome::Unproven: ++unproven; break;
                case EpsOutcome::Split: ++splits, ++patchSplits; break;
                default: ++accepted;
            }
            if (s.outcome == EpsOutcome::Split) {
                // The LIFO worklist tests the last-pushed child (the middle one) next.
                ASSERT_LT(i + 1, t.steps.size());
                EXPECT_EQ(t.steps[i + 1].depth, s.depth + 1);
                EXPECT_NEAR(area(t.steps[i + 1]), area(s) / 4, 1e-18);
            } else {
                ++leaves;
                leafArea += area(s);
            }
            // Each criterion's verdict, as the step recorded it and evaluated again here.
            if (o.criterion == EpsCriterion::Tight && s.outcome != EpsOutcome::Discarded) {
                EXPECT_TRUE(s.tightTested);
                EXPECT_EQ(s.tight.upper < 0, s.outcome == EpsOutcome::CoveredTight) << "step " << i;
            }
            if (s.outcome == EpsOutcome::CoveredTight) {
                EXPECT_FALSE(s.seedTested);
            }
            if (s.seedTested) {
                EXPECT_DOUBLE_EQ(s.seedBound, 3 * s.ball.radius / o.eps);
                EXPECT_EQ(s.lfsCentre > s.seedBound, s.outcome == EpsOutcome::AcceptedSeed) << "step " << i;
            }
            if ((k % 23) == 0 && s.outcome != EpsOutcome::Discarded) {
                ++checked;
                const bool tightOk = o.criterion == EpsCriterion::Tight &&
                                     epsCovered(*run.surface, *run.lfs, k, s.a, s.b, s.c, o.eps, [&] {
                                         CertifiedMaxOptions c = o.cover;
                                         c.pad = std::max(c.pad, 1e-9 * run.surface->diameter());
                                         return c;
                                     }());
                const EnclosingSphere ball = enclosingSphere(*run.surface, k, s.a, s.b, s.c, o.centreLevel, t.tau);
                const bool seedOk = run.lfs->lfs(ball.centre) > 3 * ball.radius / o.eps;
                if (s.outcome == EpsOutcome::CoveredTight) {
                    EXPECT_TRUE(tightOk) << "step " << i;
                }
                if (s.outcome == EpsOutcome::AcceptedSeed) {
                    EXPECT_TRUE(seedOk && !tightOk) << "step " << i;
                }
                if (s.outcome == EpsOutcome::Split) {
                    EXPECT_TRUE(!seedOk && !tightOk) << "step " << i;
                }
                if (s.seedTested) {
                    EXPECT_EQ((ball.centre - s.ball.centre).norm() + std::abs(ball.radius - s.ball.radius), 0.0);
                }
            }
        }
        EXPECT_EQ(leaves, 1 + 3 * patchSplits);
        EXPECT_NEAR(leafArea, 0.5, 1e-12) << "the leaves tile the domain u, v >= 0, u + v <= 1";
        std::set<std::pair<double, double>> mine;
        for (const Vec2& uv : t.samples)
            if (interior(uv)) mine.insert({uv.x(), uv.y()});
        EXPECT_EQ(mine, interiorOf[k]) << "the patch's interior samples";
    }
    std::printf("%s: %ld sub-triangles tested, %ld split, %ld accepted, %d re-evaluated\n", toString(o.criterion), tested,
                splits, accepted, checked);
    EXPECT_EQ(tested, sampling.subTriangles);
    EXPECT_EQ(discarded, sampling.discarded);
    EXPECT_EQ(capped, sampling.depthCapped);
    EXPECT_EQ(unproven, sampling.unproven);
    EXPECT_GT(splits, 0) << "the torus must need splits at eps = 0.5";
    EXPECT_GT(accepted, splits);
    EXPECT_GT(checked, 20);
}

INSTANTIATE_TEST_SUITE_P(Criteria, EpsRecursionTrace_, ::testing::Values(EpsCriterion::Tight, EpsCriterion::Seed),
                         [](const auto& info) { return std::string(toString(info.param)); });

TEST(EpsRecursionTrace, RefusesAPatchThatIsNotOne) {
    const AxisRun& run = torusAxis();
    EXPECT_THROW(traceEpsRecursion(*run.surface, *run.lfs, EpsSamplingOptions{}, -1), InputError);
    EXPECT_THROW(traceEpsRecursion(*run.surface, *run.lfs, EpsSamplingOptions{}, run.surface->numPatches()), InputError);
}

}  // namespace
