// The window's pipeline threads run below the UI thread (WorkerPriority.h, issue 23: frames of
// 112-230 ms while a stage computed on 2 cores).
#include "WorkerPriority.h"

#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <thread>

#include <pthread.h>

using namespace explorer;

namespace {

// A parallel loop started on a fresh thread (as the PipelineWorker's thread starts the
// pipeline's loops) while this thread sweeps, as the window does once a frame: the last nice
// value of every thread that ran a task, and a named thread's nice.
struct Seen {
    std::map<std::thread::id, int> loop;
    int named = 0;
};

Seen niceOfALoop(WorkerPriority& p) {
    std::mutex m;
    Seen seen;
    std::atomic<bool> done{false}, hasName{false};
    // As the GL driver names its threads when it makes them, with the context (before the
    // window's first sweep).
    std::thread named([&] {
        pthread_setname_np(pthread_self(), "llvmpipe-test");
        hasName = true;
        while (!done) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        seen.named = currentThreadNice();
    });
    while (!hasName) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    std::thread worker([&] {
        tbb::parallel_for(0, 400, [&](int) {
            const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(1);
            while (std::chrono::steady_clock::now() < until) {
            }
            std::lock_guard<std::mutex> lock(m);
            seen.loop[std::this_thread::get_id()] = currentThreadNice();
        });
        done = true;
    });
    while (!done) {
        p.sweep();
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    worker.join();
    named.join();
    return seen;
}

}  // namespace

TEST(WorkerPriority, PipelineThreadsRunBelowTheUiThreadNamedThreadsKeepTheirs) {
    const int ui = currentThreadNice();
    const int wanted = std::min(ui + 7, 19);
    WorkerPriority lower(wanted);
    const Seen seen = niceOfALoop(lower);
    ASSERT_FALSE(seen.loop.empty());
    EXPECT_GE(lower.threadsLowered(), 1);
    EXPECT_EQ(seen.loop.count(std::this_thread::get_id()), 0u) << "the loop ran on its own threads";
    for (const auto& [id, nice] : seen.loop) EXPECT_EQ(nice, wanted) << "a thread of the loop";
    EXPECT_EQ(currentThreadNice(), ui) << "the UI thread keeps its priority";
    EXPECT_EQ(seen.named, ui) << "a thread a library named (llvmpipe's rasterisers) keeps its priority";
}

TEST(WorkerPriority, NeverAboveTheUiThread) {
    // Asked for a nice below the UI thread's own (a UI started with nice 5), the workers get the
    // UI's: they never outrank it.
    const int ui = currentThreadNice();
    WorkerPriority lower(ui - 1);
    EXPECT_EQ(lower.nice(), ui);
    for (const auto& [id, nice] : niceOfALoop(lower).loop) EXPECT_GE(nice, ui);
}
