#include "Explorer.h"

#include "OutputNames.h"
#include "PanelText.h"
#include "Screenshot.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <thread>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numeric>

namespace explorer {

using namespace medialoop;
namespace fs = std::filesystem;

Explorer::Explorer(ExplorerOptions options) : opt(std::move(options)) {
    std::snprintf(meshPathBuf, sizeof meshPathBuf, "%s", opt.meshPath.c_str());
    scanAssets();
}

void Explorer::scanAssets() {
    assets.clear();
    std::error_code ec;
    if (!fs::is_directory(opt.assetsDir, ec)) return;
    for (const auto& e : fs::recursive_directory_iterator(opt.assetsDir, ec)) {
        if (!e.is_regular_file()) continue;
        std::string ext = e.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        if (ext == ".obj" || ext == ".off" || ext == ".ply" || ext == ".stl") assets.push_back(e.path().string());
    }
    std::sort(assets.begin(), assets.end());
}

void Explorer::initGl() { renderer.init(opt.shaderDir); }

PipelineParams Explorer::editedParams() const {
    PipelineParams p = opt.params;
    p.meshPath = meshPathBuf;
    p.displayLevel = opt.displayLevel;
    p.computeRates = scene.wantsRates();
    return p;
}

bool Explorer::parametersStale() const {
    const PipelineParams edited = editedParams();
    if (edited.meshPath.empty()) return false;  // nothing to run
    if (!shown) return true;
    // Rates the shown run has but no layer shows any more do not make it out of date.
    PipelineParams shownParams = shown->params;
    if (!edited.computeRates) shownParams.computeRates = false;
    return !sameRun(edited, shownParams);
}

void Explorer::tick() {
    const auto now = AutoRun::Clock::now();
    const PipelineParams edited = editedParams();
    autoRun.observe(edited, now);
    if (!edited.meshPath.empty() && autoRun.due(edited, requested.get(), now)) runPipeline(false);
    ensureRates();
}

void Explorer::ensureRates() {
    if (!scene.wantsRates() || !shown || !shown->finished || !shown->error.empty() || shown->params.computeRates) return;
    if (requested && requested->computeRates) return;  // already asked for
    // The shown run's parameters, not the panel's edited ones: every stage is reused and only
    // the rates are computed (in the worker).
    PipelineParams p = shown->params;
    p.computeRates = true;
    requested = std::make_unique<PipelineParams>(p);
    model.run(p);
}

bool Explorer::animating() const {
    return model.busy() || comparison.busy() || model.generation() != shownGeneration ||
           comparison.generation() != shownComparisonGeneration ||
           (autoRun.pending(editedParams(), requested.get()) && meshPathBuf[0] != 0);
}

void Explorer::runPipeline(bool synchronous) {
    opt.meshPath = meshPathBuf;
    opt.params.meshPath = opt.meshPath;
    opt.params.displayLevel = opt.displayLevel;
    opt.params.computeRates = scene.wantsRates();
    requested = std::make_unique<PipelineParams>(opt.params);
    // In the window the pipeline leaves a core to the renderer (llvmpipe draws on the CPU), so
    // that frames keep coming while it computes; headless runs use every core.
    int threads = opt.threads;
    if (threads == 0 && !synchronous) threads = std::max(1, int(std::thread::hardware_concurrency()) - 1);
    model.setThreads(threads);
    const bool compare = comparisonWanted();
    if (synchronous) {
        model.runSync(opt.params);
        if (compare) startComparison(opt.params, true);
    } else {
        model.run(opt.params);
        // Both workers share TBB's thread limit, so running them at once costs no extra cores.
        if (compare) startComparison(opt.params, false);
    }
}

void Explorer::startComparison(const PipelineParams& params, bool synchronous) {
    const PipelineParams p = comparisonParams(params);
    requestedComparison = std::make_unique<PipelineParams>(p);
    if (synchronous)
        comparison.runSync(p);
    else
        comparison.run(p);
}

void Explorer::ensureComparison() {
    if (!comparisonWanted() || !shown || !shown->mesh || !shown->error.empty()) return;
    const PipelineParams p = comparisonParams(shown->params);
    if (requestedComparison && sameRun(*requestedComparison, p)) return;
    startComparison(shown->params, false);  // under the thread limit model.setThreads() set
}

PipelineParams Explorer::comparisonParams(const PipelineParams& params) {
    PipelineParams p = params;
    p.evaluator = params.evaluator == LimitSurface::Evaluator::Exact ? LimitSurface::Evaluator::Bfr
                                                                      : LimitSurface::Evaluator::Exact;
    p.computeSampling = false;
    p.computeRates = false;  // shown for the main run only
    return p;
}

void Explorer::setDisplayLevel(int level) {
    opt.displayLevel = level;
    if (!shown) return;
    PipelineParams p = shown->params;  // not the panel's edited, not yet run parameters
    p.displayLevel = level;
    p.computeRates = p.computeRates || scene.wantsRates();
    requested = std::make_unique<PipelineParams>(p);
    model.run(p);
    if (comparisonWanted()) startComparison(p, false);
}

bool Explorer::syncWithModel() {
    const std::uint64_t g = model.generation(), gc = comparison.generation();
    if (g == shownGeneration && gc == shownComparisonGeneration) return false;
    auto r = model.result();
    shownGeneration = g;
    shownComparisonGeneration = gc;
    shownComparison = comparison.result();
    if (!r) return false;
    // Layers rebuild only the parts whose inputs changed (each stage publishes a snapshot).
    const bool newMesh = !shown || shown->mesh != r->mesh;
    shown = r;
    scene.rebuild(*r, shownComparison);
    if (scene.hasGeometry && (newMesh || !framedOnce)) {
        if (!opt.cameraFromFile || framedOnce) camera.frame(scene.lo, scene.hi);
        else camera.sceneRadius = 0.5f * scene.size();
        framedOnce = true;
    }
    return true;
}

void Explorer::renderScene(int w, int h) {
    const auto t0 = std::chrono::steady_clock::now();
    renderer.render(scene, camera, sceneX(w), sceneRight(w, h), h, settings);
    lastRenderMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void Explorer::pickAt(float px, float py, int w, int h) {
    if (!shown) return;
    glm::vec3 o, d;
    const int x0 = sceneX(w), x1 = sceneRight(w, h);
    if (px < float(x0) || px >= float(x1)) return;
    camera.ray(px - float(x0), py, x1 - x0, h, o, d);
    // With the clipping plane on, the first hit the eye sees: clipped-away parts are skipped.
    std::optional<glm::vec4> keep;
    if (settings.clip.enabled) keep = Renderer::clipPlane(scene, settings.clip);
    const auto hit = scene.raycast(*shown, o, d, keep);
    if (!hit) {
        scene.pick(*shown, -1);
        return;
    }
    scene.pick(*shown, scene.nearestFootVertex(*shown, *hit));
}

Plane Explorer::slicePlane() const {
    const glm::vec4 k = Renderer::clipPlane(scene, settings.clip);  // kept: dot(k.xyz, x) + k.w >= 0
    Plane p;
    p.normal = -Vec3(double(k.x), double(k.y), double(k.z)).normalized();
    p.offset = double(k.w);
    return p;
}

SliceStyle Explorer::sliceStyle() const {
    SliceStyle style;
    if (const Layer* l = scene.find("ma-inner")) style.inner = l->color;
    if (const Layer* l = scene.find("ma-outer")) style.outer = l->color;
    const glm::vec3 c = 0.5f * (scene.lo + scene.hi), half = 0.5f * (scene.hi - scene.lo);
    style.boxLo = c - settings.outerBoxScale * half;
    style.boxHi = c + settings.outerBoxScale * half;
    const ClipPlaneSettings& k = settings.clip;
    style.hideTimings = opt.hideTimings;
    style.planeLabel = format("azimuth %.0f, elevation %.0f deg, offset %.2f%s", double(k.azimuthDeg),
                              double(k.elevationDeg), double(k.offset), k.enabled ? "" : " (3D clipping off)");
    if (shown && shown->mesh) style.diameter = shown->mesh->stats.diameter;
    return style;
}

void Explorer::drawSliceView(int w, int h) {
    if (!slice.open) return;
    const SliceStyle style = sliceStyle();
    if (shown && shown->mesh) {
        slice.update(*shown, slicePlane(), scene.pickedVertex(), style);
    }
    slice.draw(w, h, style);
    if (slice.exportRequested) {
        slice.exportRequested = false;
        try {
            const std::string file = numberedPath(opt.outputDir, "medialoop-slice", ".svg");
            slice.writeSvg(file, style);
            notify("wrote slice figure " + file);
        } catch (const std::exception& e) {
            notify(std::string("slice export failed: ") + e.what(), true);
        }
    }
}

void Explorer::pickVertex(int v) {
    if (shown) scene.pick(*shown, v);
}

bool Explorer::focusVertex(int v) {
    if (!shown || !shown->mesh || v < 0 || std::size_t(v) >= shown->mesh->mesh.points.size()) return false;
    Vec3 p = shown->mesh->mesh.points[std::size_t(v)];
    if (shown->foot && std::size_t(v) < shown->foot->vertices.size()) p = shown->foot->vertices[std::size_t(v)].geom.p;
    const float half = kFocusFraction * float(shown->mesh->stats.diameter);
    const Camera home = camera;
    camera.frame(toGlm(p) - glm::vec3(half), toGlm(p) + glm::vec3(half));
    camera.homeTarget = home.homeTarget;
    camera.homeDistance = home.homeDistance;
    camera.homeYaw = home.homeYaw;
    camera.homePitch = home.homePitch;
    // frame() fits the clip planes to the box; keep the rest of the scene before the far one.
    camera.sceneRadius = std::max(camera.sceneRadius, 0.5f * scene.size());
    pickVertex(v);
    return true;
}

void Explorer::notify(const std::string& msg, bool error) {
    status = msg;
    statusIsError = error;
    std::printf("medialoop-explorer: %s\n", msg.c_str());
    std::fflush(stdout);
}

void Explorer::saveScreenshot(const std::string& path, int w, int h) {
    try {
        const std::string file = path.empty() ? numberedPath(opt.outputDir, "medialoop-screenshot", ".png")
                                              : fs::absolute(path).string();
        writePng(file, w, h, readFramebuffer(w, h));
        notify("wrote screenshot " + file);
    } catch (const std::exception& e) {
        notify(std::string("screenshot failed: ") + e.what(), true);
    }
}

void Explorer::exportObj() {
    if (!shown) return;
    try {
        const std::string prefix = numberedPrefix(opt.outputDir, "medialoop-export");
        const int n = scene.exportObj(prefix, *shown);
        notify("exported " + std::to_string(n) + " OBJ file(s) " + prefix + "-*.obj");
    } catch (const std::exception& e) {
        notify(std::string("export failed: ") + e.what(), true);
    }
}

void Explorer::saveCamera() {
    try {
        // A --camera file is the user's choice to overwrite; otherwise a new numbered file,
        // which Load camera then reads back.
        std::error_code ec;
        const bool given = opt.cameraFromFile;
        const std::string file = given ? fs::absolute(opt.cameraPath).string()
                                       : numberedPath(opt.outputDir, "medialoop-camera", ".json");
        const bool replaced = fs::exists(file, ec);
        camera.save(file);
        opt.cameraPath = file;
        notify(std::string(replaced ? "replaced camera file " : "saved camera to ") + file);
    } catch (const std::exception& e) {
        notify(e.what(), true);
    }
}

void Explorer::loadCamera() {
    try {
        const std::string file = fs::absolute(opt.cameraPath).string();
        camera.load(file);
        notify("loaded camera from " + file);
    } catch (const std::exception& e) {
        notify(e.what(), true);
    }
}

void Explorer::onMouseButton(int button, bool down, float x, float y, bool shift) {
    if (button < 0 || button > 2) return;
    if (shift && button == 0) button = 1;  // shift + left drag pans
    dragging_[button] = down;
    lastX_ = x;
    lastY_ = y;
}

void Explorer::onCursor(float x, float y, int viewportH) {
    const float dx = x - lastX_, dy = y - lastY_;
    lastX_ = x;
    lastY_ = y;
    if (dragging_[0]) camera.orbit(-dx * 0.008f, dy * 0.008f);
    if (dragging_[1] || dragging_[2]) camera.pan(dx, dy, float(viewportH));
}

void Explorer::onScroll(float dy) { camera.zoom(dy); }

void Explorer::onKey(int key, bool ctrl) {
    switch (key) {
        case GLFW_KEY_F:
            if (scene.hasGeometry) {
                const float yaw = camera.yaw, pitch = camera.pitch;
                camera.frame(scene.lo, scene.hi);
                camera.yaw = yaw;
                camera.pitch = pitch;
            }
            break;
        case GLFW_KEY_R: camera.reset(); break;
        case GLFW_KEY_LEFT: camera.orbit(0.1f, 0); break;
        case GLFW_KEY_RIGHT: camera.orbit(-0.1f, 0); break;
        case GLFW_KEY_UP: camera.orbit(0, 0.1f); break;
        case GLFW_KEY_DOWN: camera.orbit(0, -0.1f); break;
        case GLFW_KEY_P: wantsScreenshot = true; break;
        case GLFW_KEY_U: showUi = !showUi; break;
        case GLFW_KEY_S:
            if (ctrl) saveCamera();
            break;
        case GLFW_KEY_L:
            if (ctrl) loadCamera();
            break;
        default: break;
    }
}

void Explorer::recordFrame(double workMs) {
    frames_.record(workMs, FrameTimes::Clock::now());
}

double Explorer::avgFrameMs() const { return frames_.averageMs(FrameTimes::Clock::now()); }
double Explorer::maxFrameMs() const { return frames_.maxMs(FrameTimes::Clock::now()); }

}  // namespace explorer
