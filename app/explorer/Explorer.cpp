#include "Explorer.h"

#include "LegendOverlay.h"
#include "OutputNames.h"
#include "PanelText.h"
#include "Screenshot.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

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
    scene.setSlice(&slice);
    sceneB.setRunB(true);
    if (opt.ballsB > 0) opt.linkRuns = false;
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
    p.computeSampling = scene.wantsSampling();
    p.computeMedialMesh = false;
    p.medialMeshSpheres = 0;
    scene.requestMedialMesh(p);
    return p;
}

bool Explorer::parametersStale() const {
    const PipelineParams edited = editedParams();
    if (edited.meshPath.empty()) return false;  // nothing to run
    if (!shown) return true;
    // Rates or a sampling the shown run has but no layer shows any more do not make it out of date.
    PipelineParams shownParams = shown->params;
    if (!edited.computeRates) shownParams.computeRates = false;
    if (!edited.computeSampling) shownParams.computeSampling = false;
    if (!edited.computeMedialMesh) shownParams.computeMedialMesh = false;
    if (edited.medialMeshSpheres == 0) shownParams.medialMeshSpheres = 0;
    return !sameRun(edited, shownParams);
}

void Explorer::noteComparisonWish() {
    const bool wish = scene.wantsComparison();
    if (wish && !sceneWantedComparison_) opt.compare = true;  // lfs A - B just chosen: run B
    sceneWantedComparison_ = wish;
}

std::shared_ptr<const PipelineResult> Explorer::pairedComparison() const {
    if (!comparisonWanted() || !shown || !shownComparison) return nullptr;
    return sameRun(shownComparison->params, comparisonParams(shown->params)) ? shownComparison : nullptr;
}

std::string Explorer::comparisonWhy() const {
    if (!comparisonWanted()) return "comparison run B is off (tick it under Mesh and pipeline)";
    if (comparison.busy() || (shown && !shown->finished)) return "comparison run B: running...";
    if (shownComparison && !shownComparison->error.empty()) return "comparison run B failed: " + shownComparison->error;
    return "no comparison run of these parameters yet";
}

void Explorer::tick() {
    noteComparisonWish();
    const auto now = AutoRun::Clock::now();
    const PipelineParams edited = editedParams();
    autoRun.observe(edited, now);
    if (!edited.meshPath.empty() && autoRun.due(edited, requested.get(), now)) runPipeline(false);
    ensureOnDemandStages();
    scene.tick();  // a replay's play button
}

void Explorer::ensureOnDemandStages() {
    if (!shown || !shown->finished || !shown->error.empty()) return;
    const bool rates = scene.wantsRates() && !shown->params.computeRates;
    const bool sampling = scene.wantsSampling() && !shown->params.computeSampling;
    PipelineParams withMesh = shown->params;
    scene.requestMedialMesh(withMesh);
    const bool medialMesh = !sameRun(withMesh, shown->params);
    if (!rates && !sampling && !medialMesh) return;
    if (requested && (!rates || requested->computeRates) && (!sampling || requested->computeSampling) &&
        (!medialMesh || (requested->computeMedialMesh && requested->medialMeshSpheres >= withMesh.medialMeshSpheres)))
        return;  // asked for
    // The shown run's parameters, not the panel's edited ones: every stage is reused and only
    // the rates or the sampling are computed (in the worker).
    PipelineParams p = shown->params;
    p.computeRates = p.computeRates || rates;
    p.computeSampling = p.computeSampling || sampling;
    scene.requestMedialMesh(p);
    requested = std::make_unique<PipelineParams>(p);
    model.run(p);
}

bool Explorer::animating() const {
    return model.busy() || comparison.busy() || model.generation() != shownGeneration ||
           comparison.generation() != shownComparisonGeneration ||
           (autoRun.pending(editedParams(), requested.get()) && meshPathBuf[0] != 0) || scene.playing();
}

void Explorer::runPipeline(bool synchronous) {
    noteComparisonWish();
    opt.meshPath = meshPathBuf;
    opt.params.meshPath = opt.meshPath;
    opt.params.displayLevel = opt.displayLevel;
    opt.params.computeRates = scene.wantsRates();
    opt.params.computeSampling = scene.wantsSampling();
    opt.params.computeMedialMesh = false;
    opt.params.medialMeshSpheres = 0;
    scene.requestMedialMesh(opt.params);
    // Refused before it starts: the last good result stays on screen, the reason beside Run.
    try {
        checkPipelineParams(opt.params);
    } catch (const medialoop::InputError& e) {
        notify(std::string("not run: ") + e.what(), true);
        return;
    }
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
    if (!comparisonWanted()) {
        // Unticked: B stops, and nothing of it stays on screen (syncWithModel).
        if (comparison.busy()) comparison.cancel();
        requestedComparison.reset();
        return;
    }
    if (!shown || !shown->mesh || !shown->error.empty()) return;
    // The comparison of what A runs now, not of the older result still shown while A computes
    // (that restarted B with the old parameters, then again with the new ones).
    const PipelineParams& a = model.busy() && requested ? *requested : shown->params;
    const PipelineParams p = comparisonParams(a);
    if (requestedComparison && sameRun(*requestedComparison, p)) return;
    startComparison(a, false);  // under the thread limit model.setThreads() set
}

void Explorer::setDisplayLevel(int level) {
    opt.displayLevel = level;
    if (!shown) return;
    PipelineParams p = shown->params;  // not the panel's edited, not yet run parameters
    p.displayLevel = level;
    p.computeRates = p.computeRates || scene.wantsRates();
    p.computeSampling = p.computeSampling || scene.wantsSampling();
    scene.requestMedialMesh(p);
    requested = std::make_unique<PipelineParams>(p);
    model.run(p);
    if (comparisonWanted()) startComparison(p, false);
}

bool Explorer::syncWithModel() {
    const std::uint64_t g = model.generation(), gc = comparison.generation();
    const bool wanted = comparisonWanted();
    if (g == shownGeneration && gc == shownComparisonGeneration && wanted == lastWanted_) {
        syncSceneB();  // side by side ticked after the runs
        return false;
    }
    auto r = model.result();
    shownGeneration = g;
    shownComparisonGeneration = gc;
    lastWanted_ = wanted;
    shownComparison = wanted ? comparison.result() : nullptr;
    if (!r) return false;
    // Layers rebuild only the parts whose inputs changed (each stage publishes a snapshot).
    // A run with another evaluator or approx level loads the same mesh again: the camera stays
    // (it went home, away from the EV being compared); only another control mesh reframes.
    const bool newMesh = !shown || !shown->mesh || !r->mesh ||
                         (shown->mesh != r->mesh && (shown->mesh->mesh.points != r->mesh->mesh.points ||
                                                     shown->mesh->mesh.faces != r->mesh->mesh.faces));
    shown = r;
    const auto paired = pairedComparison();
    scene.comparisonWhy = paired ? std::string() : comparisonWhy();
    scene.rebuild(r, paired);
    lastPaired_ = paired.get();
    syncSceneB();
    if (scene.hasGeometry && (newMesh || !framedOnce)) {
        if (!opt.cameraFromFile || framedOnce) camera.frame(scene.lo, scene.hi);
        else camera.sceneRadius = 0.5f * scene.size();
        framedOnce = true;
    }
    return true;
}

void Explorer::syncSceneB() {
    if (!opt.sideBySide || !shown) return;
    const auto paired = pairedComparison();
    if (!paired || !paired->mesh) return;
    if (sceneB.result() == paired.get() && sceneB.rebuiltWith() == shown.get()) return;
    const bool first = !sceneB.result();
    // A new B scene starts with A's choices (then its own, unless the runs are linked).
    if (first || opt.linkRuns) sceneB.copyChoicesFrom(scene);
    if (first && opt.ballsB > 0)
        if (Layer* balls = sceneB.find("balls")) balls->setCount(opt.ballsB);
    sceneB.rebuild(paired, shown);
    syncPickToB();
}

void Explorer::renderScene(int w, int h) {
    const auto t0 = std::chrono::steady_clock::now();
    // The slice-3d layer draws the slice view's section, also with the 2D window closed.
    const Layer* slice3d = scene.find("slice-3d");
    if (slice3d && slice3d->visible && shown && shown->mesh)
        slice.update(*shown, slicePlane(), scene.pickedVertex(), sliceStyle());
    syncSceneB();
    if (splitView()) {
        // One camera and the colour ranges are shared; each scene keeps its own state (its
        // run's approx level, caps, lfs, pick, ball count). Linked, the panel's choices made
        // in A's scene are B's too.
        if (opt.linkRuns) sceneB.copyChoicesFrom(scene);
        sceneB.shareRangesFrom(scene);
        const int mid = splitX(w, h);
        renderer.render(scene, camera, sceneX(w), mid, h, settings);
        renderer.render(sceneB, camera, mid, sceneRight(w, h), h, settings, false);
    } else {
        renderer.render(scene, camera, sceneX(w), sceneRight(w, h), h, settings);
    }
    lastRenderMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void Explorer::pickAt(float px, float py, int w, int h) {
    if (!shown) return;
    glm::vec3 o, d;
    int x0 = sceneX(w), x1 = sceneRight(w, h);
    if (px < float(x0) || px >= float(x1)) return;
    // Side by side: a click in B's half is cast against B's surface; both halves then pick the
    // foot point nearest to the hit, each in its own run.
    const bool inB = splitView() && px >= float(splitX(w, h)) && shownComparison;
    if (splitView()) (inB ? x0 : x1) = splitX(w, h);
    camera.ray(px - float(x0), py, x1 - x0, h, o, d);
    // With the clipping plane on, the first hit the eye sees: clipped-away parts are skipped.
    std::optional<glm::vec4> keep;
    if (settings.clip.enabled) keep = Renderer::clipPlane(scene, settings.clip);
    const auto hit = inB ? sceneB.raycast(*shownComparison, o, d, keep) : scene.raycast(*shown, o, d, keep);
    if (!hit) {
        scene.pick(*shown, -1);
        if (shownComparison && opt.sideBySide) sceneB.pick(*shownComparison, -1);
        return;
    }
    scene.pick(*shown, scene.nearestFootVertex(*shown, *hit));
    if (shownComparison && opt.sideBySide) sceneB.pick(*shownComparison, sceneB.nearestFootVertex(*shownComparison, *hit));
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
    if (!shown) return;
    scene.pick(*shown, v);
    syncPickToB();
}

void Explorer::syncPickToB() {
    if (!opt.sideBySide || !shownComparison || !shownComparison->foot || !shown || !shown->foot) return;
    const int v = scene.pickedVertex();
    if (v < 0 || std::size_t(v) >= shown->foot->vertices.size()) {
        sceneB.pick(*shownComparison, -1);
        return;
    }
    const glm::vec3 p = toGlm(shown->foot->vertices[std::size_t(v)].geom.p);
    sceneB.pick(*shownComparison, sceneB.nearestFootVertex(*shownComparison, p));
}

bool Explorer::framePick() {
    const int v = scene.pickedVertex();
    if (!shown || !shown->foot || v < 0 || std::size_t(v) >= shown->foot->vertices.size()) return false;
    const Vec3 foot = shown->foot->vertices[std::size_t(v)].geom.p;
    const double D = shown->mesh ? shown->mesh->stats.diameter : 1.0;
    // The picked element is the foot point with its maximal spheres: the box holds the foot
    // point and every bounded sphere up to D across, and at least kFocusFraction D.
    Vec3 lo = foot - Vec3::Constant(kFocusFraction * D), hi = foot + Vec3::Constant(kFocusFraction * D);
    if (shown->spheres)
        for (const auto* side : {&shown->spheres->inner, &shown->spheres->outer}) {
            if (std::size_t(v) >= side->size()) continue;
            const MedialSphere& s = (*side)[std::size_t(v)];
            if (s.status == SphereStatus::Unbounded || !(s.radius < 0.5 * D)) continue;
            lo = lo.cwiseMin(s.centre - Vec3::Constant(s.radius));
            hi = hi.cwiseMax(s.centre + Vec3::Constant(s.radius));
        }
    const Camera home = camera;
    camera.frame(toGlm(lo), toGlm(hi));
    camera.yaw = home.yaw, camera.pitch = home.pitch;
    camera.homeTarget = home.homeTarget;
    camera.homeDistance = home.homeDistance;
    return true;
}

void Explorer::drawViewLabels(int w, int h) {
    if (!splitView() || !shown) return;
    ImDrawList* dl = ImGui::GetForegroundDrawList();
    const bool current = shownComparison && scene.comparison() == shownComparison.get() && !comparison.busy();
    const std::string a = "A: " + describeRun(shown->params);
    const std::string b = "B: " + (shownComparison ? describeRun(shownComparison->params) : std::string("-")) +
                          (current ? "" : "  (running...)");
    const float pad = 6.0f;
    const int mid = splitX(w, h);
    auto label = [&](float x, float right, const std::string& text) {
        dl->PushClipRect(ImVec2(x, 0), ImVec2(right - 2, float(h)));
        const ImVec2 size = ImGui::CalcTextSize(text.c_str());
        dl->AddRectFilled(ImVec2(x + pad - 3, pad - 2), ImVec2(x + pad + size.x + 3, pad + size.y + 2),
                          IM_COL32(255, 255, 255, 210), 3.0f);
        dl->AddText(ImVec2(x + pad, pad), IM_COL32(20, 20, 20, 255), text.c_str());
        dl->PopClipRect();
    };
    label(float(sceneX(w)), float(mid), a);
    label(float(mid), float(sceneRight(w, h)), b);
    // The seam between the halves.
    dl->AddLine(ImVec2(float(mid) + 0.5f, 0), ImVec2(float(mid) + 0.5f, float(h)), IM_COL32(90, 90, 90, 255), 1.0f);
}

void Explorer::drawLegend(int w, int h) {
    if (!legend) return;
    std::vector<Legend> all = scene.legends();
    if (splitView()) appendUnique(all, sceneB.legends());
    // Under the side-by-side labels.
    const float top = splitView() ? ImGui::GetTextLineHeight() + 12.0f : 0.0f;
    drawLegendOverlay(all, float(sceneX(w)), float(sceneRight(w, h)), top);
    (void)h;
}

void Explorer::drawReadout(int w, int h) {
    if (!readout) return;
    std::string text;
    for (const auto& l : scene.layers())
        if (l->visible)
            for (const std::string& line : l->readout()) text += (text.empty() ? "" : "\n") + line;
    if (text.empty()) return;
    ImDrawList* dl = ImGui::GetForegroundDrawList();
    const ImVec2 size = ImGui::CalcTextSize(text.c_str());
    const float pad = 6.0f, x = float(sceneX(w)) + 2 * pad, y = float(h) - size.y - 3 * pad;
    dl->AddRectFilled(ImVec2(x - pad, y - pad), ImVec2(x + size.x + pad, y + size.y + pad), IM_COL32(255, 255, 255, 225),
                      3.0f);
    dl->AddRect(ImVec2(x - pad, y - pad), ImVec2(x + size.x + pad, y + size.y + pad), IM_COL32(90, 90, 90, 255), 3.0f);
    dl->AddText(ImVec2(x, y), IM_COL32(20, 20, 20, 255), text.c_str());
}

bool Explorer::focusVertex(int v) {
    if (!shown || !shown->mesh || v < 0 || std::size_t(v) >= shown->mesh->mesh.points.size()) return false;
    const TriMesh& control = shown->mesh->mesh;
    Vec3 p = control.points[std::size_t(v)], normal = Vec3::Zero();
    if (shown->foot && std::size_t(v) < shown->foot->vertices.size()) {
        p = shown->foot->vertices[std::size_t(v)].geom.p;  // the limit point (Tessellation.h)
        normal = shown->foot->vertices[std::size_t(v)].geom.normal();
    }
    // The EV's own size where it is smaller than the model's close-up: its ring of patches (the
    // longest control edge at it) fills the view on a dense mesh, where a fixed fraction of D
    // showed hundreds of patches around it.
    double ring = 0;
    for (const auto& f : control.faces)
        for (int i = 0; i < 3; ++i)
            if (f[std::size_t(i)] == v)
                for (int j = 1; j < 3; ++j) ring = std::max(ring, (control.points[std::size_t(f[std::size_t((i + j) % 3)])] - control.points[std::size_t(v)]).norm());
    const float closeUp = kFocusFraction * float(shown->mesh->stats.diameter);
    const float half = ring > 0 ? std::min(closeUp, float(0.75 * ring)) : closeUp;
    const Camera home = camera;
    camera.frame(toGlm(p) - glm::vec3(half), toGlm(p) + glm::vec3(half));
    // Down the limit normal from outside: the old direction put the EV on the silhouette or
    // the eye inside the surface.
    if (normal.squaredNorm() > 0) camera.lookFrom(toGlm(normal));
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

void Explorer::handleInput(const InputEvent& e, bool uiMouse, bool uiKeys, float sx, float sy, int fw, int fh) {
    const bool shift = (e.mods & GLFW_MOD_SHIFT) != 0;
    switch (e.kind) {
        case InputEvent::Kind::MouseButton: {
            if (e.code < 0 || e.code > 2) break;
            if (e.down) {
                if (uiMouse) break;  // a press on the panel is ImGui's
                scenePress_[e.code] = true;
                if (e.code == 0) pressX_ = e.x, pressY_ = e.y;
                onMouseButton(e.code, true, float(e.x), float(e.y), shift);
                break;
            }
            // A left click without drag picks a foot point.
            if (e.code == 0 && scenePress_[0] && std::abs(e.x - pressX_) + std::abs(e.y - pressY_) < 3.0)
                pickAt(float(e.x) * sx, float(e.y) * sy, fw, fh);
            scenePress_[e.code] = false;
            onMouseButton(e.code, false, float(e.x), float(e.y), shift);
            break;
        }
        case InputEvent::Kind::CursorPos: onCursor(float(e.x), float(e.y), int(float(fh) / std::max(sy, 1e-6f))); break;
        case InputEvent::Kind::Scroll:
            if (!uiMouse) onScroll(float(e.y));
            break;
        case InputEvent::Kind::Key:
            if (e.down && !uiKeys) onKey(e.code, (e.mods & GLFW_MOD_CONTROL) != 0);
            break;
        case InputEvent::Kind::Char: break;  // ImGui's only
    }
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
        case GLFW_KEY_C: framePick(); break;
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
