#include "HeadlessRender.h"

#include "ImGuiGlue.h"
#include "OffscreenTarget.h"
#include "RunParameters.h"
#include "Screenshot.h"

#include "medialoop/base/AtomicFile.h"
#include "medialoop/base/Errors.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

namespace explorer {

using medialoop::InputError;
using medialoop::PipelineResult;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

void drawHeadlessFrames(Explorer& app, int w, int h, bool ui) {
    app.showUi = ui;
    const bool imgui = app.needsImGui();
    const int frames = imgui ? 3 : 1;
    for (int f = 0; f < frames; ++f) {
        const auto frameStart = Clock::now();
        app.renderScene(w, h);
        if (imgui) {
            imguiNewFrame(nullptr, w, h, 1.0f / 60.0f);
            if (ui) app.drawPanel(w, h);
            app.drawSliceView(w, h);
            app.drawViewLabels(w, h);
            app.drawReadout(w, h);
            app.drawLegend(w, h);
            imguiRender();
        }
        glFinish();
        app.recordFrame(std::chrono::duration<double, std::milli>(Clock::now() - frameStart).count());
    }
}

void parseClipPlane(const std::string& s, ClipPlaneSettings& c) {
    char a = 0, b = 0;
    std::istringstream in(s);
    const std::string shown = s.size() > 60 ? s.substr(0, 57) + "..." : s;
    std::string rest;
    if (!(in >> c.azimuthDeg >> a >> c.elevationDeg >> b >> c.offset) || a != ',' || b != ',' || (in >> rest))
        throw InputError("--clip must be AZIMUTH,ELEVATION,OFFSET (degrees, degrees, -1..1), got '" + shown + "'");
    // The panel's ranges: an angle beyond them is a typo, an offset beyond +-1 a plane off the model.
    if (!(std::abs(c.azimuthDeg) <= 360 && std::abs(c.elevationDeg) <= 90 && std::abs(c.offset) <= 1))
        throw InputError("--clip: azimuth must be in [-360, 360], elevation in [-90, 90] and offset in [-1, 1], got '" + shown + "'");
    c.enabled = true;
}

namespace {

struct JobOutcome {
    int pngs = 0;
    bool reused = false;  // every pipeline stage came from the job before
    double pipelineSec = 0;
    int samples = 0;
    std::string firstPng;
};

ExplorerOptions jobOptions(const BatchJob& job, const ExplorerOptions& base) {
    ExplorerOptions opt = base;
    opt.meshPath = job.mesh;
    if (job.level) opt.params.level = *job.level;
    if (job.displayLevel) opt.displayLevel = *job.displayLevel;
    if (job.approxLevel) opt.params.approxLevelSmooth = *job.approxLevel;
    if (job.singularRings) opt.params.singularRings = *job.singularRings;
    if (job.eps) opt.params.eps = *job.eps;
    if (job.evaluator) opt.params.evaluator = medialoop::LimitSurface::parseEvaluator(*job.evaluator);
    if (job.criterion) opt.params.criterion = medialoop::parseEpsCriterion(*job.criterion);
    if (job.method) opt.params.method = medialoop::parseMedialMethod(*job.method);
    if (job.compareWith) opt.compareWith = parseComparisonSpec(*job.compareWith);
    if (job.sideBySide) opt.sideBySide = true;
    if (job.ballsB > 0) opt.ballsB = job.ballsB;
    if (!opt.compareWith.empty() || opt.sideBySide) opt.compare = true;
    opt.cameraFromFile = !job.cameraFile.empty() || !job.cameraJson.empty();
    if (!job.cameraFile.empty()) opt.cameraPath = job.cameraFile;
    return opt;
}

// One job, start to PNGs; throws on any error (the caller reports it in one line).
JobOutcome renderJob(const BatchJob& job, const BatchOptions& o, const std::string& outDir,
                     std::shared_ptr<const PipelineResult>& previous,
                     std::shared_ptr<const PipelineResult>& previousComparison) {
    JobOutcome out;
    Explorer app(jobOptions(job, o.base));
    if (!job.layers.empty()) app.scene.applyLayerList(job.layers);
    if (!job.overlay.empty()) {
        const std::string error = app.scene.find("overlay")->openFile(job.overlay);
        if (!error.empty()) throw InputError(error);
    }
    for (const auto& [name, f] : job.opacity) {
        Layer* l = app.scene.find(name);
        if (!l) throw InputError("opacity: unknown layer '" + name + "' (known: " + Scene::knownLayerNames() + ")");
        l->opacity = f;
    }
    if (job.clip) parseClipPlane(*job.clip, app.settings.clip);
    if (!job.cameraFile.empty()) app.camera.load(job.cameraFile);
    if (!job.cameraJson.empty()) {
        try {
            app.camera.fromJson(job.cameraJson);
        } catch (const std::exception& e) {
            throw InputError(std::string("bad camera: ") + e.what());
        }
    }
    app.initGl();
    app.model.adopt(previous);
    app.comparison.adopt(previousComparison);
    const auto t0 = Clock::now();
    app.runPipeline(true);
    app.syncWithModel();
    out.pipelineSec = std::chrono::duration<double>(Clock::now() - t0).count();
    if (!app.shown) throw InputError("the pipeline produced no result");
    if (!app.shown->error.empty()) throw InputError(app.shown->error);
    out.reused = previous && sameRun(previous->params, app.shown->params) && previous->surface == app.shown->surface;
    // Kept only after a successful run: a failed job does not spoil the next one's reuse.
    previous = app.model.result();
    previousComparison = app.comparison.result();
    if (job.pickVertex >= 0) {
        if (!app.shown->foot || job.pickVertex >= int(app.shown->foot->vertices.size()))
            throw InputError("pick_vertex " + std::to_string(job.pickVertex) + " is not a foot-point vertex");
        app.pickVertex(job.pickVertex);
    }
    if (job.focusVertex >= 0 && !app.focusVertex(job.focusVertex))
        throw InputError("focus_vertex " + std::to_string(job.focusVertex) + " is not a control vertex");
    if (job.framePick && !app.framePick()) throw InputError("frame_pick needs a pick (pick_vertex)");
    if (job.balls > 0) app.scene.find("balls")->setCount(job.balls);
    if (!job.evTable.empty()) app.scene.find("extraordinary")->setTable(job.evTable);
    app.readout = job.readout;
    app.legend = job.legend;
    if (job.yawDeg) app.camera.yaw = float(*job.yawDeg * M_PI / 180.0);
    if (job.pitchDeg) app.camera.pitch = float(*job.pitchDeg * M_PI / 180.0);
    app.camera.distance /= job.zoom;

    const int w = job.sizeGiven ? job.width : o.width, h = job.sizeGiven ? job.height : o.height;
    const bool transparent = job.transparent.value_or(o.transparent);
    OffscreenTarget target(w, h, job.msaa.value_or(o.msaa));
    out.samples = target.samples();
    app.settings.backgroundAlpha = transparent ? 0.0f : 1.0f;
    app.showUi = job.ui;
    const bool imgui = app.needsImGui();
    if (imgui) imguiInit(nullptr);
    const float yaw0 = app.camera.yaw;
    const int frames = std::max(job.turntable, 1);
    for (int f = 0; f < frames; ++f) {
        // Turntable: around the world z axis (the camera's yaw), a full turn in FRAMES steps.
        app.camera.yaw = yaw0 + float(2.0 * M_PI * f / frames);
        target.bind();
        drawHeadlessFrames(app, w, h, job.ui);
        const std::string png = (fs::path(outDir) / batchPngName(job, job.turntable > 0 ? f : -1)).string();
        writePng(png, w, h, target.read(transparent));
        if (out.firstPng.empty()) out.firstPng = png;
        ++out.pngs;
    }
    if (imgui) imguiShutdown(nullptr);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (job.evTableCsv)
        medialoop::writeTextFiles({{(fs::path(outDir) / batchCsvName(job)).string(),
                                    app.scene.find("extraordinary")->tableCsv(app.shown.get(), app.scene.comparison())}});
    return out;
}

}  // namespace

int runBatch(const BatchOptions& o) {
    const BatchFile file = loadBatchJobs(o.jobsPath);
    const std::string outDir = fs::absolute(!o.outputDir.empty() ? o.outputDir
                                            : !file.outputDir.empty() ? file.outputDir
                                                                      : std::string(".")).string();
    std::error_code ec;
    fs::create_directories(outDir, ec);
    if (!fs::is_directory(outDir)) throw InputError("cannot create the output folder '" + outDir + "'");
    const int n = int(file.jobs.size());
    int failed = 0, pngs = 0;
    std::shared_ptr<const PipelineResult> previous, previousComparison;
    const auto start = Clock::now();
    for (int i = 0; i < n; ++i) {
        const BatchJob& job = file.jobs[std::size_t(i)];
        const std::string head = "medialoop-explorer: batch [" + std::to_string(i + 1) + "/" + std::to_string(n) +
                                 "] '" + job.name + "' (entry " + std::to_string(job.entry) + "): ";
        if (!job.error.empty()) {
            std::fprintf(stderr, "%sskipped: %s\n", head.c_str(), job.error.c_str());
            ++failed;
            continue;
        }
        const auto t0 = Clock::now();
        try {
            const JobOutcome r = renderJob(job, o, outDir, previous, previousComparison);
            pngs += r.pngs;
            const double sec = std::chrono::duration<double>(Clock::now() - t0).count();
            std::fprintf(stderr, "%s%d PNG%s in %.2f s (pipeline %.2f s%s%s) -> %s\n", head.c_str(), r.pngs,
                         r.pngs == 1 ? "" : "s", sec, r.pipelineSec, r.reused ? ", reused" : "",
                         r.samples > 1 ? (", msaa " + std::to_string(r.samples)).c_str() : "", r.firstPng.c_str());
        } catch (const std::exception& e) {
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            std::fprintf(stderr, "%sfailed: %s\n", head.c_str(), e.what());
            ++failed;
        }
    }
    std::fprintf(stderr, "medialoop-explorer: batch: %d of %d jobs rendered, %d PNGs in %s, %.1f s%s\n", n - failed, n,
                 pngs, outDir.c_str(), std::chrono::duration<double>(Clock::now() - start).count(),
                 failed ? (", " + std::to_string(failed) + " failed").c_str() : "");
    return failed ? 1 : 0;
}

}  // namespace explorer
