#include "Explorer.h"

#include "Screenshot.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <thread>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <tuple>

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

void Explorer::runPipeline(bool synchronous) {
    opt.meshPath = meshPathBuf;
    opt.params.meshPath = opt.meshPath;
    opt.params.displayLevel = opt.displayLevel;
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

namespace {
// The parameters a comparison run depends on (not eps: it computes no sampling).
auto runKey(const PipelineParams& p) {
    return std::make_tuple(p.meshPath, p.level, p.startLevel, p.tolExp, p.approxLevelSmooth, int(p.evaluator),
                           p.displayLevel, int(p.search), p.useCache, p.cacheDir);
}
}  // namespace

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
    if (requestedComparison && runKey(*requestedComparison) == runKey(p)) return;
    startComparison(shown->params, false);  // under the thread limit model.setThreads() set
}

PipelineParams Explorer::comparisonParams(const PipelineParams& params) {
    PipelineParams p = params;
    p.evaluator = params.evaluator == LimitSurface::Evaluator::Exact ? LimitSurface::Evaluator::Bfr
                                                                      : LimitSurface::Evaluator::Exact;
    p.computeSampling = false;
    return p;
}

void Explorer::setDisplayLevel(int level) {
    opt.displayLevel = level;
    if (!shown) return;
    PipelineParams p = shown->params;  // not the panel's edited, not yet run parameters
    p.displayLevel = level;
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
    renderer.render(scene, camera, sceneX(w), w, h, settings);
    lastRenderMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void Explorer::pickAt(float px, float py, int w, int h) {
    if (!shown) return;
    glm::vec3 o, d;
    const int x0 = sceneX(w);
    if (px < float(x0)) return;
    camera.ray(px - float(x0), py, w - x0, h, o, d);
    const auto hit = scene.raycast(*shown, o, d);
    if (!hit) {
        scene.pick(*shown, -1);
        return;
    }
    if (settings.clip.enabled) {
        const glm::vec4 pl = Renderer::clipPlane(scene, settings.clip);
        if (glm::dot(glm::vec3(pl), *hit) + pl.w < 0) return;  // hit a clipped-away part
    }
    scene.pick(*shown, scene.nearestFootVertex(*shown, *hit));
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

void Explorer::notify(const std::string& msg) {
    status = msg;
    std::printf("medialoop-explorer: %s\n", msg.c_str());
    std::fflush(stdout);
}

void Explorer::saveScreenshot(const std::string& path, int w, int h) {
    try {
        writePng(path, w, h, readFramebuffer(w, h));
        notify("wrote " + path);
    } catch (const std::exception& e) {
        notify(std::string("screenshot failed: ") + e.what());
    }
}

void Explorer::exportObj() {
    if (!shown) return;
    try {
        const int n = scene.exportObj(opt.exportPrefix, *shown);
        notify("exported " + std::to_string(n) + " OBJ file(s) to " + opt.exportPrefix + "-*.obj");
    } catch (const std::exception& e) {
        notify(std::string("export failed: ") + e.what());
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
            if (ctrl) {
                try {
                    camera.save(opt.cameraPath);
                    notify("saved camera to " + opt.cameraPath);
                } catch (const std::exception& e) {
                    notify(e.what());
                }
            }
            break;
        case GLFW_KEY_L:
            if (ctrl) {
                try {
                    camera.load(opt.cameraPath);
                    notify("loaded camera from " + opt.cameraPath);
                } catch (const std::exception& e) {
                    notify(e.what());
                }
            }
            break;
        default: break;
    }
}

void Explorer::recordFrame(double frameMs, double renderMs) {
    frames_.emplace_back(frameMs, renderMs);
    while (frames_.size() > 120) frames_.pop_front();
}

double Explorer::avgFrameMs() const {
    if (frames_.empty()) return 0;
    double s = 0;
    for (const auto& f : frames_) s += f.first;
    return s / double(frames_.size());
}

double Explorer::maxFrameMs() const {
    double m = 0;
    for (const auto& f : frames_) m = std::max(m, f.first);
    return m;
}

}  // namespace explorer
