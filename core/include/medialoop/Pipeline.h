#pragma once
// The whole pipeline (mesh -> surface -> foot points -> spheres -> MA soups -> lfs ->
// eps-samples -> triangulation) run by a background worker thread, with per-stage
// progress, cancellation and reuse of every stage whose inputs did not change.
#include "medialoop/MedialAxis.h"
#include "medialoop/MeshValidation.h"

#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace medialoop {

class PatchBvh;
struct EpsSampling;

struct PipelineParams {
    std::string meshPath;
    int level = 4;            // l: foot-point tessellation level
    int startLevel = 16;      // l': Newton start values
    int tolExp = 6;           // m: tau_mesh = D 10^-m
    double eps = 0.5;         // eps in (0, 1]
    int approxLevelSmooth = 6;
    bool computeAxis = true;
    bool computeSampling = true;
    bool useCache = true;
    std::string cacheDir;     // empty: default cache folder
    RadiusSearch search = RadiusSearch::ShrinkingBall;
    int displayLevel = 0;     // > 0: also a tessellation at this level and lfs at its vertices
};

// Immutable snapshot: fields are filled stage by stage; a null field is not (yet) computed.
struct PipelineResult {
    PipelineParams params;
    std::shared_ptr<const ValidatedMesh> mesh;
    std::shared_ptr<const LimitSurface> surface;
    std::shared_ptr<const PatchBvh> bvh;
    std::shared_ptr<const Tessellation> foot;
    std::shared_ptr<const MedialSpheres> spheres;
    std::shared_ptr<const MedialAxis> axis;
    std::shared_ptr<const LfsOracle> lfs;
    std::shared_ptr<const EpsSampling> eps;
    // For viewers (PipelineParams::displayLevel): computed here so that no UI thread waits.
    std::shared_ptr<const Tessellation> display;
    std::shared_ptr<const std::vector<double>> displayLfs;  // per display vertex, with lfs
    bool axisFromCache = false;
    std::vector<std::pair<std::string, double>> timings;  // stage -> seconds, in order
    std::string error;        // set when a stage failed (e.g. the mesh's validation message)
    bool finished = false;    // all requested stages done (or failed)
};

struct StageState {
    std::string name;
    double fraction = 0;
    double seconds = 0;
    bool done = false;
};

// Runs the pipeline synchronously, reusing the stages of PREVIOUS whose inputs match.
// Each completed stage is published through ON_STAGE (may be empty).
std::shared_ptr<const PipelineResult> runPipeline(
    const PipelineParams& params, std::shared_ptr<const PipelineResult> previous, const ProgressCallback& progress,
    const CancelToken* cancel,
    const std::function<void(std::shared_ptr<const PipelineResult>)>& onStage = {});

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
    std::vector<StageState> stages_;
    std::thread thread_;
};

}  // namespace medialoop
