#include "medialoop/Pipeline.h"
#include "medialoop/EpsSampling.h"
#include "medialoop/Errors.h"
#include "medialoop/MedialAxisCache.h"
#include "medialoop/PatchBvh.h"

#include <chrono>

namespace medialoop {
namespace {

using Clock = std::chrono::steady_clock;

void checkParams(const PipelineParams& p) {
    if (p.level < 1 || p.level > 128) throw InputError("--level l must be in [1, 128], got " + std::to_string(p.level));
    if (p.startLevel < 1 || p.startLevel > 256)
        throw InputError("--start-level l' must be in [1, 256], got " + std::to_string(p.startLevel));
    if (p.tolExp < 1 || p.tolExp > 15) throw InputError("--tol-exp m must be in [1, 15], got " + std::to_string(p.tolExp));
    if (!(p.eps > 0 && p.eps <= 1)) throw InputError("--eps must be in (0, 1], got " + std::to_string(p.eps));
    if (p.approxLevelSmooth < 1 || p.approxLevelSmooth > 10)
        throw InputError("--approx-level must be in [1, 10], got " + std::to_string(p.approxLevelSmooth));
}

}  // namespace

std::shared_ptr<const PipelineResult> runPipeline(
    const PipelineParams& params, std::shared_ptr<const PipelineResult> prev, const ProgressCallback& progress,
    const CancelToken* cancel, const std::function<void(std::shared_ptr<const PipelineResult>)>& onStage) {
    auto res = std::make_shared<PipelineResult>();
    res->params = params;
    auto publish = [&] {
        if (onStage) onStage(std::make_shared<const PipelineResult>(*res));
    };
    auto timed = [&](const std::string& name, auto&& fn) {
        auto t0 = Clock::now();
        fn();
        res->timings.emplace_back(name, std::chrono::duration<double>(Clock::now() - t0).count());
        publish();
    };
    try {
        checkParams(params);
        const PipelineParams* pp = prev ? &prev->params : nullptr;
        const bool sameSurface = pp && prev->surface && pp->meshPath == params.meshPath &&
                                 pp->approxLevelSmooth == params.approxLevelSmooth;
        if (sameSurface) {
            res->mesh = prev->mesh;
            res->surface = prev->surface;
        } else {
            timed("load", [&] { res->mesh = std::make_shared<ValidatedMesh>(loadControlMesh(params.meshPath)); });
            timed("limit surface", [&] {
                LimitSurface::Options o;
                o.approxLevelSmooth = params.approxLevelSmooth;
                res->surface = std::make_shared<LimitSurface>(res->mesh->mesh, o, progress, cancel);
            });
        }
        if (params.displayLevel > 0) {
            if (sameSurface && prev->display && pp->displayLevel == params.displayLevel) res->display = prev->display;
            else res->display = std::make_shared<Tessellation>(tessellate(*res->surface, params.displayLevel, {}, cancel));
        }
        if (sameSurface && prev->foot && pp->level == params.level) res->foot = prev->foot;
        else timed("tessellation", [&] { res->foot = std::make_shared<Tessellation>(tessellate(*res->surface, params.level, progress, cancel)); });
        if (!params.computeAxis) {
            res->finished = true;
            publish();
            return res;
        }
        const bool sameAxis = sameSurface && prev->spheres && pp->level == params.level &&
                              pp->startLevel == params.startLevel && pp->tolExp == params.tolExp &&
                              pp->search == params.search;
        if (sameSurface && prev->bvh && pp->startLevel == params.startLevel) res->bvh = prev->bvh;
        if (sameAxis) {
            res->spheres = prev->spheres;
            res->axis = prev->axis;
            res->lfs = prev->lfs;
            res->axisFromCache = prev->axisFromCache;
        } else {
            MedialAxisKey key{hashMesh(res->mesh->mesh), params.level, params.startLevel, params.tolExp,
                              params.approxLevelSmooth, params.search};
            const std::string dir = params.cacheDir.empty() ? defaultCacheDir() : params.cacheDir;
            if (params.useCache) {
                if (auto cached = loadCachedSpheres(dir, key, res->foot->vertices.size())) {
                    res->spheres = std::make_shared<MedialSpheres>(std::move(*cached));
                    res->axisFromCache = true;
                }
            }
            if (!res->spheres) {
                if (!res->bvh)
                    timed("patch bvh", [&] { res->bvh = std::make_shared<PatchBvh>(*res->surface, params.startLevel, progress, cancel); });
                timed("medial spheres", [&] {
                    MedialSphereOptions o;
                    o.startLevel = params.startLevel;
                    o.tolExp = params.tolExp;
                    o.search = params.search;
                    res->spheres = std::make_shared<MedialSpheres>(
                        computeMedialSpheres(*res->surface, *res->bvh, *res->foot, o, progress, cancel));
                });
                if (params.useCache) storeCachedSpheres(dir, key, *res->spheres);
            }
            timed("ma soups", [&] { res->axis = std::make_shared<MedialAxis>(buildMedialAxis(*res->foot, *res->spheres)); });
            timed("lfs oracle", [&] { res->lfs = std::make_shared<LfsOracle>(*res->axis); });
        }
        if (res->display) {
            if (prev && prev->displayLfs && prev->display == res->display && prev->lfs == res->lfs) {
                res->displayLfs = prev->displayLfs;
            } else {
                std::vector<Vec3> q;
                q.reserve(res->display->vertices.size());
                for (const auto& v : res->display->vertices) q.push_back(v.geom.p);
                res->displayLfs = std::make_shared<const std::vector<double>>(res->lfs->lfs(q));
                publish();
            }
        }
        if (params.computeSampling) {
            const bool sameEps = sameAxis && prev->eps && pp->eps == params.eps;
            if (sameEps) res->eps = prev->eps;
            else {
                timed("eps sampling", [&] {
                    EpsSamplingOptions o;
                    o.eps = params.eps;
                    o.tolExp = params.tolExp;
                    res->eps = std::make_shared<EpsSampling>(
                        computeEpsSampling(*res->surface, *res->lfs, o, progress, cancel));
                });
            }
        }
    } catch (const Cancelled&) {
        res->error = "cancelled";
    } catch (const InputError& e) {
        res->error = e.what();
    } catch (const std::exception& e) {
        res->error = std::string("internal error: ") + e.what();
    }
    res->finished = true;
    publish();
    return res;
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
    return stages_;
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
        auto stageStart = std::make_shared<Clock::time_point>(Clock::now());
        ProgressCallback progress = [this, stageStart](const std::string& stage, double f) {
            std::lock_guard<std::mutex> lock(mutex_);
            if (stages_.empty() || stages_.back().name != stage) {
                if (!stages_.empty()) stages_.back().done = true;
                stages_.push_back({stage, 0, 0, false});
                *stageStart = Clock::now();
            }
            stages_.back().fraction = f;
            stages_.back().seconds = std::chrono::duration<double>(Clock::now() - *stageStart).count();
        };
        auto onStage = [this](std::shared_ptr<const PipelineResult> r) {
            std::lock_guard<std::mutex> lock(mutex_);
            if (r->error == "cancelled") return;  // keep showing the last good result
            result_ = std::move(r);
            ++generation_;
        };
        runPipeline(params, previous, progress, &cancel_, onStage);
        std::lock_guard<std::mutex> lock(mutex_);
        if (!stages_.empty()) stages_.back().done = true;
        busy_ = false;
    }
}

}  // namespace medialoop
