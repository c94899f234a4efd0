#include "medialoop/pipeline/PipelineWorker.h"

namespace medialoop {

using Clock = std::chrono::steady_clock;

void StageTracker::update(const std::string& stage, double fraction) {
    if (stages_.empty() || stages_.back().name != stage) {
        if (!stages_.empty()) stages_.back().done = true;
        stages_.push_back({stage, 0, 0, false});
        start_ = Clock::now();
    }
    stages_.back().fraction = fraction;
    stages_.back().seconds = std::chrono::duration<double>(Clock::now() - start_).count();
}

void StageTracker::finishAll() {
    for (StageState& s : stages_) s.done = true;
}

PipelineWorker::PipelineWorker() : thread_([this] { loop(); }) {}

PipelineWorker::~PipelineWorker() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
        cancel_.cancel();
    }
    wake_.notify_all();
    thread_.join();
}

void PipelineWorker::run(const PipelineParams& params) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        pending_ = std::make_unique<PipelineParams>(params);
        cancel_.cancel();  // a running job stops at its next progress step
    }
    wake_.notify_all();
}

void PipelineWorker::cancel() {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_.reset();
    cancel_.cancel();
}

bool PipelineWorker::busy() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return busy_ || pending_;
}

std::shared_ptr<const PipelineResult> PipelineWorker::result() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return result_;
}

std::uint64_t PipelineWorker::generation() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return generation_;
}

std::vector<StageState> PipelineWorker::stages() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return stages_.stages();
}

void PipelineWorker::loop() {
    for (;;) {
        PipelineParams params;
        std::shared_ptr<const PipelineResult> previous;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            wake_.wait(lock, [&] { return stop_ || pending_; });
            if (stop_) return;
            params = *pending_;
            pending_.reset();
            cancel_.reset();
            busy_ = true;
            stages_.clear();
            // Reuse from the last complete (not cancelled) result only.
            previous = result_;
        }
        ProgressCallback progress = [this](const std::string& stage, double f) {
            std::lock_guard<std::mutex> lock(mutex_);
            stages_.update(stage, f);
        };
        auto onStage = [this](std::shared_ptr<const PipelineResult> r) {
            std::lock_guard<std::mutex> lock(mutex_);
            if (r->cancelled) return;  // keep showing the last good result
            result_ = std::move(r);
            ++generation_;
        };
        runPipeline(params, previous, progress, &cancel_, onStage);
        std::lock_guard<std::mutex> lock(mutex_);
        stages_.finishAll();
        busy_ = false;
    }
}

}  // namespace medialoop
