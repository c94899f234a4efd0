// Stale parameters and auto-run (RunParameters.h): which edits make the view out of date, and
// that auto-run waits until the parameters have stopped changing (a drag or typing ends in
// one run, not one per frame), then does not run again for the same parameters.
#include "RunParameters.h"

#include <gtest/gtest.h>

using explorer::AutoRun;
using medialoop::PipelineParams;

TEST(RunParameters, EditsThatChangeTheResultAreStaleThreadsAndCacheFolderAreNot) {
    PipelineParams a;
    a.meshPath = "m.obj";
    PipelineParams b = a;
    EXPECT_TRUE(explorer::sameRun(a, b));
    b.cacheDir = "/elsewhere";
    EXPECT_TRUE(explorer::sameRun(a, b));
    for (auto edit : {+[](PipelineParams& p) { p.level = 5; }, +[](PipelineParams& p) { p.eps = 0.25; },
                      +[](PipelineParams& p) { p.meshPath = "n.obj"; }, +[](PipelineParams& p) { p.tolExp = 8; },
                      +[](PipelineParams& p) { p.approxLevelSmooth = 2; }, +[](PipelineParams& p) { p.singularRings = 0; },
                      +[](PipelineParams& p) { p.displayLevel = 7; },
                      +[](PipelineParams& p) { p.evaluator = medialoop::LimitSurface::Evaluator::Exact; },
                      +[](PipelineParams& p) { p.method = medialoop::MedialMethod::VoronoiPoles; },
                      +[](PipelineParams& p) { p.criterion = medialoop::EpsCriterion::Seed; },
                      +[](PipelineParams& p) { p.computeRates = true; }}) {
        PipelineParams c = a;
        edit(c);
        EXPECT_FALSE(explorer::sameRun(a, c));
    }
}

TEST(RunParameters, AutoRunWaitsForTheEditsToSettleAndRunsOnce) {
    using namespace std::chrono_literals;
    AutoRun autoRun;
    PipelineParams ran;
    ran.meshPath = "m.obj";
    PipelineParams edited = ran;
    const auto t0 = AutoRun::Clock::now();
    autoRun.observe(edited, t0);
    edited.level = 5;
    autoRun.observe(edited, t0 + 10ms);
    EXPECT_FALSE(autoRun.due(edited, &ran, t0 + 2s)) << "off by default";
    autoRun.enabled = true;
    EXPECT_TRUE(autoRun.pending(edited, &ran));
    EXPECT_FALSE(autoRun.due(edited, &ran, t0 + 100ms)) << "still within the debounce";
    // Dragging on: every change restarts the wait.
    edited.level = 6;
    autoRun.observe(edited, t0 + 300ms);
    EXPECT_FALSE(autoRun.due(edited, &ran, t0 + 600ms));
    EXPECT_TRUE(autoRun.due(edited, &ran, t0 + 300ms + AutoRun::kDebounce));
    // Once run, the same parameters are not due again.
    ran = edited;
    EXPECT_FALSE(autoRun.pending(edited, &ran));
    EXPECT_FALSE(autoRun.due(edited, &ran, t0 + 10s));
    // Nothing run yet: due after the debounce.
    EXPECT_TRUE(autoRun.due(edited, nullptr, t0 + 10s));
}
