// The pipeline in core: stages in order with progress, cooperative cancellation, reuse of
// unchanged stages across runs, and a bad mesh reported as an error, not a crash.
#include "medialoop/sampling/EpsSampling.h"
#include "medialoop/pipeline/PipelineWorker.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <thread>

using namespace medialoop;

namespace {
PipelineParams params(const std::string& mesh, int level) {
    PipelineParams p;
    p.meshPath = std::string(MEDIALOOP_ASSETS_DIR) + "/" + mesh;
    p.level = level;
    p.useCache = false;
    return p;
}
}  // namespace

TEST(Pipeline, StagesReportProgressInOrder) {
    std::mutex m;
    std::vector<std::string> stages;
    double lastFraction = -1;
    bool monotone = true;
    auto progress = [&](const std::string& s, double f) {
        std::lock_guard<std::mutex> lock(m);
        if (stages.empty() || stages.back() != s) {
            stages.push_back(s);
            lastFraction = -1;
        }
        monotone = monotone && f >= lastFraction && f <= 1.0;
        lastFraction = f;
    };
    auto r = runPipeline(params("eight400.off", 2), nullptr, progress, nullptr);
    ASSERT_TRUE(r->error.empty()) << r->error;
    ASSERT_TRUE(r->finished && r->spheres && r->axis && r->lfs && r->eps);
    // eight400 at l = 2 has points above the lfs error target after one round of refinement.
    const std::vector<std::string> expected = {"limit surface", "tessellation", "start values", "medial spheres",
                                               "lfs refinement (round 1)", "lfs refinement (round 2)",
                                               "eps sampling", "triangulation"};
    EXPECT_EQ(stages, expected);
    EXPECT_TRUE(monotone);
    EXPECT_EQ(r->foot->vertices.size(), r->spheres->inner.size());
}

TEST(Pipeline, CancellationStopsTheSphereStage) {
    CancelToken cancel;
    std::atomic<bool> sawSpheres{false};
    auto progress = [&](const std::string& s, double f) {
        if (s == "medial spheres" && f > 0) {
            sawSpheres = true;
            cancel.cancel();
        }
    };
    const auto t0 = std::chrono::steady_clock::now();
    auto r = runPipeline(params("hand480.off", 12), nullptr, progress, &cancel);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_TRUE(sawSpheres);
    EXPECT_TRUE(r->cancelled) << r->error;
    EXPECT_FALSE(r->spheres);  // a cancelled stage publishes nothing half-done
    EXPECT_TRUE(r->surface && r->foot);
    EXPECT_LT(seconds, 5.0);  // the full l = 12 sphere stage takes about 9 s on two cores
}

TEST(Pipeline, WorkerReusesTheMedialAxisWhenOnlyEpsChanges) {
    PipelineWorker worker;
    auto waitIdle = [&] {
        for (int i = 0; i < 600 && worker.busy(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
        ASSERT_FALSE(worker.busy());
    };
    PipelineParams p = params("eight400.off", 2);
    p.eps = 1.0;
    worker.run(p);
    waitIdle();
    auto first = worker.result();
    ASSERT_TRUE(first && first->finished && first->error.empty() && first->eps);
    p.eps = 0.5;
    worker.run(p);
    waitIdle();
    auto second = worker.result();
    ASSERT_TRUE(second && second->finished && second->eps);
    EXPECT_GT(worker.generation(), 1u);
    EXPECT_EQ(first->spheres.get(), second->spheres.get());  // same object: not recomputed
    EXPECT_EQ(first->surface.get(), second->surface.get());
    EXPECT_NE(first->eps.get(), second->eps.get());
    EXPECT_GE(second->eps->samples.size(), first->eps->samples.size());
}

TEST(Pipeline, BadMeshIsAnErrorMessage) {
    PipelineWorker worker;
    PipelineParams p;
    p.meshPath = "/nonexistent/mesh.off";
    worker.run(p);
    for (int i = 0; i < 200 && worker.busy(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    auto r = worker.result();
    ASSERT_TRUE(r);
    EXPECT_NE(r->error.find("missing file"), std::string::npos) << r->error;
    EXPECT_FALSE(r->surface);
}

// A valid control mesh whose limit surface folds through itself: every command is told (the
// mesh's warnings, so the CLI prints it and every summary.json carries it).
TEST(Pipeline, SelfIntersectingLimitSurfaceIsStated) {
    for (const auto& [file, folded] : {std::pair<std::string, bool>{std::string(MEDIALOOP_ASSETS_DIR) + "/../tests/data/good/folded_icosphere.off", true},
                                       {std::string(MEDIALOOP_ASSETS_DIR) + "/eight400.off", false}}) {
        SCOPED_TRACE(file);
        PipelineParams p;
        p.meshPath = file;
        p.computeAxis = false;
        const auto r = runPipeline(p, nullptr, {}, nullptr);
        ASSERT_TRUE(r->error.empty()) << r->error;
        ASSERT_TRUE(r->selfIntersection);
        EXPECT_EQ(r->selfIntersection->intersectingPairs > 0, folded);
        bool warned = false;
        for (const std::string& w : r->mesh->warnings) warned |= w.find("intersects itself") != std::string::npos;
        EXPECT_EQ(warned, folded);
    }
}

// The display vertices' lfs source (PipelineResult::displayLfsSide) comes with displayLfs from
// the same queries: one side per vertex, the oracle's own answer, and displayLfs unchanged by
// it; a rerun that reuses the display lfs reuses the sides too.
TEST(Pipeline, DisplayLfsSideComesWithTheDisplayLfs) {
    PipelineParams p = params("hand480.off", 2);
    p.computeSampling = false;
    p.displayLevel = 3;
    const auto r = runPipeline(p, nullptr, {}, nullptr);
    ASSERT_TRUE(r->error.empty()) << r->error;
    ASSERT_TRUE(r->display && r->displayLfs && r->displayLfsSide && r->lfs);
    ASSERT_EQ(r->displayLfsSide->size(), r->display->vertices.size());
    ASSERT_EQ(r->displayLfs->size(), r->display->vertices.size());
    int inner = 0, outer = 0;
    for (std::size_t i = 0; i < r->display->vertices.size(); ++i) {
        const Vec3& q = r->display->vertices[i].geom.p;
        LfsSide side;
        EXPECT_EQ(r->lfs->lfs(q, side), (*r->displayLfs)[i]);
        EXPECT_EQ(r->lfs->lfs(q), (*r->displayLfs)[i]) << "lfs values unchanged";
        EXPECT_EQ(side, (*r->displayLfsSide)[i]) << i;
        ((*r->displayLfsSide)[i] == LfsSide::Inner ? inner : outer)++;
    }
    EXPECT_GT(inner, 0);
    EXPECT_GT(outer, 0) << "the hand's outer MA sets lfs between the fingers";
    const auto again = runPipeline(p, r, {}, nullptr);
    EXPECT_EQ(again->displayLfs, r->displayLfs);
    EXPECT_EQ(again->displayLfsSide, r->displayLfsSide);
}
