// The explorer's Cancel button (Model::cancel on core's PipelineWorker): a run stopped while a
// given stage is computing becomes idle within a second, keeps showing the stages before it
// (the worker never publishes a cancelled snapshot); a run started afterwards completes. (A
// user once saw "running..." 37 s after two clicks on a stuck eps-sampling.)
#include "Model.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <thread>

using namespace medialoop;
using Clock = std::chrono::steady_clock;

namespace {

// LEVEL 10: ~22k foot points, the sphere stage runs for many seconds; eps 0.08: a sampling of
// minutes.
PipelineParams heavyParams(int level) {
    PipelineParams p;
    p.meshPath = std::string(MEDIALOOP_ASSETS_DIR) + "/hand480.off";
    p.level = level;
    p.eps = 0.08;
    p.useCache = false;
    return p;
}

// Waits until stage NAME has started and not finished; false on timeout or if the run ended.
bool waitForStage(const explorer::Model& m, const std::string& name, double timeoutS) {
    const auto t0 = Clock::now();
    while (std::chrono::duration<double>(Clock::now() - t0).count() < timeoutS) {
        for (const StageState& s : m.stages())
            if (s.name == name && !s.done && s.fraction > 0) return true;
        if (!m.busy() && m.result() && m.result()->finished) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
}

double secondsUntilIdle(const explorer::Model& m, double timeoutS) {
    const auto t0 = Clock::now();
    while (m.busy()) {
        const double s = std::chrono::duration<double>(Clock::now() - t0).count();
        if (s > timeoutS) return s;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

void cancelDuring(const std::string& stage, int level, double waitS) {
    SCOPED_TRACE(stage);
    explorer::Model model;
    model.run(heavyParams(level));
    ASSERT_TRUE(waitForStage(model, stage, waitS)) << "stage " << stage << " never ran";
    model.cancel();
    const double s = secondsUntilIdle(model, 30);
    std::printf("cancel during %s: idle after %.3f s\n", stage.c_str(), s);
    EXPECT_LT(s, 1.0) << "Cancel took " << s << " s during " << stage;
    // The worker keeps showing the last good snapshot: the stages before the cancelled one.
    const auto r = model.result();
    ASSERT_TRUE(r);
    EXPECT_FALSE(r->finished);
    EXPECT_TRUE(r->mesh && r->surface && r->foot) << "stages before the cancelled one are kept";
    if (stage == "eps sampling") {
        EXPECT_TRUE(r->spheres && r->lfs);
        EXPECT_FALSE(r->eps);
    } else {
        EXPECT_FALSE(r->spheres);
    }
}

}  // namespace

TEST(ModelCancel, StopsTheSphereSearchWithinOneSecond) { cancelDuring("medial spheres", 10, 120); }

TEST(ModelCancel, StopsTheEpsSamplingWithinOneSecondAndTheNextRunCompletes) {
    cancelDuring("eps sampling", 4, 300);
    // After a cancel the same model runs again to the end (small job).
    explorer::Model model;
    PipelineParams p = heavyParams(2);
    p.eps = 1.0;
    model.run(p);
    model.cancel();
    secondsUntilIdle(model, 30);
    model.run(p);
    secondsUntilIdle(model, 300);
    ASSERT_TRUE(model.result());
    EXPECT_TRUE(model.result()->finished);
    EXPECT_FALSE(model.result()->cancelled) << model.result()->error;
    EXPECT_TRUE(model.result()->eps);
}
