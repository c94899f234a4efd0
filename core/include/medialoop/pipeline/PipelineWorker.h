#pragma once
// runPipeline() in a background thread: the explorer's model. A new run() cancels the
// running job, which stops at its next progress step; snapshots appear stage by stage.
#include "medialoop/pipeline/Pipeline.h"

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace medialoop {

struct StageState {
    std::string name;
    double fraction = 0;
    double seconds = 0;
    bool done = false;
};

// Collects ProgressCallback calls into one StageState per stage, with its elapsed time.
// Not thread-safe by itself: callers serialise (the worker under its mutex).
class StageTracker {
public:
    void update(const std::string& stage, double fraction);
    void finishAll();
    void clear() { stages_.clear(); }
    const std::vector<StageState>& stages() const { return stages_; }

private:
    std::vector<StageState> stages_;
    std::chrono::steady_clock::time_point start_;
};

class PipelineWorker {
public:
    PipelineWorker();
    ~PipelineWorker();  // cancels and joins
    PipelineWorker(const PipelineWorker&) = delete;
    PipelineWorker& operator=(const PipelineWorker&) = delete;

    // Cancels any running job and starts PARAMS; returns immediately.
    void run(const PipelineParams& params);
    void cancel();
    bool busy() const;
    // Latest snapshot (never null after the first run() call has published anything).
    std::shared_ptr<const PipelineResult> result() const;
    // Bumped whenever result() changes: the explorer re-uploads when it differs.
    std::uint64_t generation() const;
    std::vector<StageState> stages() const;

private:
    void loop();
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::unique_ptr<PipelineParams> pending_;
    bool stop_ = false, busy_ = false;
    CancelToken cancel_;
    std::shared_ptr<const PipelineResult> result_;
    std::uint64_t generation_ = 0;
    StageTracker stages_;
    std::thread thread_;
};

}  // namespace medialoop
