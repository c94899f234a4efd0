#include "Model.h"

#include "medialoop/Errors.h"

#include <tbb/global_control.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace explorer {

using namespace medialoop;

#if MEDIALOOP_HAVE_PIPELINE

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
    std::vector<StageState> stages;
    auto t0 = std::chrono::steady_clock::now();
    auto progress = [&](const std::string& stage, double f) {
        if (stages.empty() || stages.back().name != stage) {
            stages.push_back({stage, 0, 0, false});
            t0 = std::chrono::steady_clock::now();
        }
        stages.back().fraction = f;
        stages.back().seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    // The progress callback may be called from TBB workers: serialise it.
    std::mutex m;
    ProgressCallback cb = [&](const std::string& s, double f) {
        std::lock_guard<std::mutex> lock(m);
        progress(s, f);
    };
    impl_->syncResult = runPipeline(params, impl_->syncResult, cb, nullptr);
    for (auto& s : stages) s.done = true;
    impl_->syncStages = stages;
    ++impl_->syncGeneration;
}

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

#else  // !MEDIALOOP_HAVE_PIPELINE: mesh + limit surface only

namespace {

std::shared_ptr<const PipelineResult> runLocal(const PipelineParams& params, const CancelToken* cancel,
                                               const std::function<void(const std::string&, double, bool)>& stage,
                                               const std::function<void(std::shared_ptr<const PipelineResult>)>& pub) {
    auto r = std::make_shared<PipelineResult>();
    r->params = params;
    try {
        stage("mesh", 0, false);
        r->mesh = std::make_shared<const ValidatedMesh>(loadControlMesh(params.meshPath));
        stage("mesh", 1, true);
        pub(std::make_shared<const PipelineResult>(*r));
        LimitSurface::Options o;
        o.approxLevelSmooth = params.approxLevelSmooth;
        stage("surface", 0, false);
        r->surface = std::make_shared<const LimitSurface>(
            r->mesh->mesh, o, [&](const std::string&, double f) { stage("surface", f, false); }, cancel);
        stage("surface", 1, true);
    } catch (const Cancelled&) {
        r->error = "cancelled";
    } catch (const std::exception& e) {
        r->error = e.what();
    }
    r->finished = true;
    auto out = std::shared_ptr<const PipelineResult>(r);
    pub(out);
    return out;
}

}  // namespace

struct Model::Impl {
    mutable std::mutex mutex;
    std::condition_variable wake;
    std::unique_ptr<PipelineParams> pending;
    bool stop = false, isBusy = false;
    CancelToken cancelToken;
    std::shared_ptr<const PipelineResult> result;
    std::uint64_t generation = 0;
    std::vector<StageState> stages;
    std::chrono::steady_clock::time_point t0;
    std::unique_ptr<tbb::global_control> threads;
    std::thread thread;

    void setStage(const std::string& name, double f, bool done) {
        std::lock_guard<std::mutex> lock(mutex);
        if (stages.empty() || stages.back().name != name) {
            stages.push_back({name, 0, 0, false});
            t0 = std::chrono::steady_clock::now();
        }
        stages.back().fraction = f;
        stages.back().done = done;
        stages.back().seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    void publish(std::shared_ptr<const PipelineResult> r) {
        std::lock_guard<std::mutex> lock(mutex);
        result = std::move(r);
        ++generation;
    }
    void loop() {
        std::unique_lock<std::mutex> lock(mutex);
        for (;;) {
            wake.wait(lock, [&] { return stop || pending; });
            if (stop) return;
            PipelineParams p = *pending;
            pending.reset();
            isBusy = true;
            stages.clear();
            cancelToken.reset();
            lock.unlock();
            runLocal(
                p, &cancelToken, [&](const std::string& s, double f, bool d) { setStage(s, f, d); },
                [&](std::shared_ptr<const PipelineResult> r) { publish(std::move(r)); });
            lock.lock();
            isBusy = pending != nullptr;
        }
    }
};

Model::Model() : impl_(std::make_unique<Impl>()) { impl_->thread = std::thread([this] { impl_->loop(); }); }
Model::~Model() {
    {
        std::lock_guard<std::mutex> lock(impl_->mutex);
        impl_->stop = true;
        impl_->cancelToken.cancel();
    }
    impl_->wake.notify_all();
    impl_->thread.join();
}

void Model::run(const PipelineParams& params) {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->pending = std::make_unique<PipelineParams>(params);
    impl_->isBusy = true;
    impl_->cancelToken.cancel();
    impl_->wake.notify_all();
}

void Model::runSync(const PipelineParams& params) {
    auto r = runLocal(
        params, nullptr, [&](const std::string& s, double f, bool d) { impl_->setStage(s, f, d); },
        [](std::shared_ptr<const PipelineResult>) {});
    impl_->publish(r);
}

void Model::cancel() { impl_->cancelToken.cancel(); }
bool Model::busy() const {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    return impl_->isBusy;
}
std::shared_ptr<const PipelineResult> Model::result() const {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    return impl_->result;
}
std::uint64_t Model::generation() const {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    return impl_->generation;
}
std::vector<StageState> Model::stages() const {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    return impl_->stages;
}
void Model::setThreads(int n) {
    impl_->threads.reset();
    if (n > 0) impl_->threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, n);
}

#endif

}  // namespace explorer
