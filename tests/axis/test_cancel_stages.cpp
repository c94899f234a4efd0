// Every long stage stops within a second of its CancelToken being set from another thread,
// mid-way: the sphere search, the patch sample grid behind the closest-point certification,
// the uniform tessellation, the eps-sampling recursion and its triangulation, CGAL's Delaunay
// refinement of the remesh, and the analysis. Each stage runs in a worker thread; the test thread waits until the stage's
// progress shows it is under way (a fraction past its start), cancels, and times the return.
#include "AxisTestUtil.h"

#include "medialoop/base/Errors.h"
#include "medialoop/mesh/ShapeGenerators.h"
#include "medialoop/sampling/EpsAnalysis.h"
#include "medialoop/sampling/EpsSampling.h"
#include "medialoop/sampling/LfsRemesh.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <future>
#include <mutex>

using namespace axistest;

namespace {

using Clock = std::chrono::steady_clock;

struct CancelTiming {
    bool reached = false;    // the stage got past MIN_FRACTION before finishing
    bool cancelled = false;  // it threw Cancelled
    double secondsToStop = 0;
};

// Runs STAGE(progress, cancel) in a thread; once the progress callback reports STAGE_NAME at
// MIN_FRACTION or more and SETTLE seconds more have passed, cancels and measures until the
// thread is done.
CancelTiming cancelMidway(const std::string& stageName, double minFraction, double settle,
                          const std::function<void(const ProgressCallback&, const CancelToken*)>& stage) {
    CancelToken token;
    std::mutex m;
    std::condition_variable cv;
    bool midway = false, done = false;
    const ProgressCallback progress = [&](const std::string& name, double f) {
        if (name != stageName || f < minFraction) return;
        std::lock_guard<std::mutex> lock(m);
        midway = true;
        cv.notify_all();
    };
    CancelTiming t;
    auto worker = std::async(std::launch::async, [&] {
        try {
            stage(progress, &token);
        } catch (const Cancelled&) {
            t.cancelled = true;
        }
        std::lock_guard<std::mutex> lock(m);
        done = true;
        cv.notify_all();
    });
    {
        std::unique_lock<std::mutex> lock(m);
        cv.wait(lock, [&] { return midway || done; });
        cv.wait_for(lock, std::chrono::duration<double>(settle), [&] { return done; });
        t.reached = midway && !done;
    }
    const auto t0 = Clock::now();
    token.cancel();
    worker.get();
    t.secondsToStop = std::chrono::duration<double>(Clock::now() - t0).count();
    std::printf("%s: cancelled %s, stopped after %.3f s\n", stageName.c_str(), t.cancelled ? "yes" : "no",
                t.secondsToStop);
    return t;
}

void expectStopsWithinOneSecond(const CancelTiming& t) {
    EXPECT_TRUE(t.reached) << "the stage finished before it could be cancelled mid-way: make it longer";
    EXPECT_TRUE(t.cancelled);
    EXPECT_LT(t.secondsToStop, 1.0);
}

const AxisRun& eightAxis() {
    static const AxisRun run = runAxis(loadControlMesh(asset("eight400.off")).mesh, 3);
    return run;
}

TEST(CancelStages, SphereSearch) {
    const AxisRun& run = eightAxis();
    const Tessellation foot = tessellate(*run.surface, 24);  // ~115k foot points: a minute or more
    expectStopsWithinOneSecond(cancelMidway("medial spheres", 0.01, 0.2, [&](const ProgressCallback& p, const CancelToken* c) {
        computeMedialSpheres(*run.surface, *run.bvh, foot, MedialSphereOptions{}, p, c);
    }));
}

TEST(CancelStages, PatchSampleGridOfTheCertification) {
    const LimitSurface surface(loadControlMesh(asset("hand480.off")).mesh);
    expectStopsWithinOneSecond(cancelMidway("start values", 0.05, 0.0, [&](const ProgressCallback& p, const CancelToken* c) {
        PatchBvh(surface, 128, p, c);
    }));
}

TEST(CancelStages, UniformTessellation) {
    const LimitSurface surface(loadControlMesh(asset("hand480.off")).mesh);
    expectStopsWithinOneSecond(cancelMidway("tessellation", 0.05, 0.0, [&](const ProgressCallback& p, const CancelToken* c) {
        tessellate(surface, 128, p, c);  // 7.9 M triangles
    }));
}

TEST(CancelStages, EpsSamplingRecursion) {
    const AxisRun& run = eightAxis();
    EpsSamplingOptions o;
    o.eps = 0.01;  // ~10^8 triangles: hours; a patch alone takes minutes, so no fraction to wait for
    expectStopsWithinOneSecond(cancelMidway("eps sampling", 0.0, 1.0, [&](const ProgressCallback& p, const CancelToken* c) {
        computeEpsSampling(*run.surface, *run.lfs, o, p, c);
    }));
}

TEST(CancelStages, EpsTriangulation) {
    const AxisRun& run = eightAxis();
    EpsSamplingOptions o;
    o.eps = 0.25;  // ~250k triangles: the triangulation takes a second or more
    expectStopsWithinOneSecond(cancelMidway("triangulation", 0.0, 0.0, [&](const ProgressCallback& p, const CancelToken* c) {
        computeEpsSampling(*run.surface, *run.lfs, o, p, c);
    }));
}

TEST(CancelStages, RemeshDelaunayRefinement) {
    const AxisRun& run = eightAxis();
    RemeshOptions o;
    o.eps = 0.05;  // ~0.5 M facets: CGAL's refinement alone runs for minutes
    expectStopsWithinOneSecond(cancelMidway("remesh: Delaunay refinement (round 1)", 0.0, 1.0,
                                            [&](const ProgressCallback& p, const CancelToken* c) {
                                                remeshLimitSurface(*run.bvh, *run.lfs, o, p, c);
                                            }));
}

TEST(CancelStages, Analysis) {
    const AxisRun& run = eightAxis();
    EpsSamplingOptions o;
    o.eps = 0.5;
    const EpsSampling eps = computeEpsSampling(*run.surface, *run.lfs, o);
    expectStopsWithinOneSecond(cancelMidway("analysis", 0.01, 0.0, [&](const ProgressCallback& p, const CancelToken* c) {
        analyzeEpsSampling(*run.surface, eps, *run.lfs, 64, p, c);  // 0.8 M points
    }));
}

}  // namespace
