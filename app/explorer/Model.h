#pragma once
// The explorer's view of the pipeline: core's PipelineWorker (background thread) in the
// window, runPipeline() synchronously for --headless; both publish PipelineResult snapshots.
#include "medialoop/pipeline/PipelineWorker.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace explorer {

class Model {
public:
    Model();
    ~Model();
    Model(const Model&) = delete;
    Model& operator=(const Model&) = delete;

    void run(const medialoop::PipelineParams& params);      // returns at once
    void runSync(const medialoop::PipelineParams& params);  // blocks until finished
    // The next runSync() reuses the stages of PREVIOUS whose inputs match (a batch job after
    // one of the same mesh and parameters recomputes nothing).
    void adopt(std::shared_ptr<const medialoop::PipelineResult> previous);
    void cancel();
    bool busy() const;
    std::shared_ptr<const medialoop::PipelineResult> result() const;
    std::uint64_t generation() const;
    std::vector<medialoop::StageState> stages() const;
    // Max TBB worker threads for the pipeline, 0 = all cores.
    void setThreads(int n);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace explorer
