#include "Model.h"

#include "medialoop/base/Errors.h"

#include <tbb/global_control.h>

#include <mutex>

namespace explorer {

using namespace medialoop;

struct Model::Impl {
    PipelineWorker worker;
    std::shared_ptr<const PipelineResult> syncResult;
    std::uint64_t syncGeneration = 0;
    std::vector<StageState> syncStages;
    bool useSync = false;
    std::unique_ptr<tbb::global_control> threads;
};

Model::Model() : impl_(std::make_unique<Impl>()) {}
Model::~Model() = default;

void Model::run(const PipelineParams& params) {
    impl_->useSync = false;
    impl_->worker.run(params);
}

void Model::runSync(const PipelineParams& params) {
    impl_->useSync = true;
    StageTracker stages;
    std::mutex m;  // the progress callback may be called from TBB workers
    ProgressCallback progress = [&](const std::string& s, double f) {
        std::lock_guard<std::mutex> lock(m);
        stages.update(s, f);
    };
    impl_->syncResult = runPipeline(params, impl_->syncResult, progress, nullptr);
    stages.finishAll();
    impl_->syncStages = stages.stages();
    ++impl_->syncGeneration;
}

void Model::adopt(std::shared_ptr<const PipelineResult> previous) { impl_->syncResult = std::move(previous); }

void Model::cancel() { impl_->worker.cancel(); }
bool Model::busy() const { return !impl_->useSync && impl_->worker.busy(); }
std::shared_ptr<const PipelineResult> Model::result() const {
    return impl_->useSync ? impl_->syncResult : impl_->worker.result();
}
std::uint64_t Model::generation() const {
    return impl_->useSync ? impl_->syncGeneration + (1ull << 40) : impl_->worker.generation();
}
std::vector<StageState> Model::stages() const { return impl_->useSync ? impl_->syncStages : impl_->worker.stages(); }
void Model::setThreads(int n) {
    impl_->threads.reset();
    if (n > 0) impl_->threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, n);
}

}  // namespace explorer
