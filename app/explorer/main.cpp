// medialoop-explorer [MESH]: interactive viewer (GLFW + OpenGL 3.3 core + Dear ImGui) and
// --headless renderer (OSMesa) sharing one renderer, one set of shaders and one panel.
#include "ParameterValidators.h"
#include "Contexts.h"
#include "Explorer.h"
#include "Gl.h"
#include "HeadlessRender.h"
#include "ImGuiGlue.h"
#include "OffscreenTarget.h"
#include "Screenshot.h"
#include "WorkerPriority.h"
#include "medialoop/base/AtomicFile.h"

#include "medialoop/base/Errors.h"
#include "medialoop/sampling/EpsSizeEstimate.h"

#include <CLI/CLI.hpp>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>

using namespace explorer;
using medialoop::InputError;

namespace {

[[noreturn]] void fail(const std::string& msg) {
    std::fprintf(stderr, "medialoop-explorer: error: %s\n", msg.c_str());
    std::exit(2);
}

void parseSize(const std::string& s, int& w, int& h) {
    char x = 0;
    std::istringstream in(s);
    if (!(in >> w >> x >> h) || (x != 'x' && x != 'X') || w < 16 || h < 16 || w > 8192 || h > 8192)
        throw InputError("--size must be WIDTHxHEIGHT between 16 and 8192, got '" + s + "'");
}


// The window's input: the callbacks only queue it (InputQueue.h); the loop hands one frame's
// events to ImGui and the explorer, so that none is lost however slow a frame is.
InputQueue g_input;
// Set by every input callback: the window draws a few frames after input, none when idle.
bool g_inputSeen = true;

void cbAnyInput(GLFWwindow*) { g_inputSeen = true; }
void cbWindowSize(GLFWwindow*, int, int) { g_inputSeen = true; }
void cbChar(GLFWwindow*, unsigned int c) {
    g_inputSeen = true;
    g_input.character(c);
}
void cbFocus(GLFWwindow* w, int focused) {
    g_inputSeen = true;
    ImGui_ImplGlfw_WindowFocusCallback(w, focused);  // the backend installed no callbacks
}
void cbCursorEnter(GLFWwindow* w, int entered) {
    g_inputSeen = true;
    ImGui_ImplGlfw_CursorEnterCallback(w, entered);
}

void cbMouseButton(GLFWwindow* w, int button, int action, int mods) {
    double x, y;
    glfwGetCursorPos(w, &x, &y);  // used only before the first cursor event
    g_inputSeen = true;
    g_input.mouseButton(button, action == GLFW_PRESS, mods, x, y);
}

void cbCursor(GLFWwindow*, double x, double y) {
    g_inputSeen = true;
    g_input.cursor(x, y);
}

void cbScroll(GLFWwindow*, double dx, double dy) {
    g_inputSeen = true;
    g_input.scroll(dx, dy);
}

void cbKey(GLFWwindow*, int key, int, int action, int mods) {
    g_inputSeen = true;
    g_input.key(key, action != GLFW_RELEASE, mods);
}

// One picture: the scene (and with UI the panel) into an offscreen target, multisampled with
// MSAA > 1 and resolved before readback; TRANSPARENT keeps the background's alpha 0.
int runHeadless(Explorer& app, int w, int h, const std::string& screenshot, bool ui, int pickVertex, int focusVertex,
                bool framePick,
                const std::string& sliceSvg, int msaa, bool transparent, const std::string& evCsv) {
    HeadlessContext ctx(w, h);
    app.initGl();
    const auto t0 = std::chrono::steady_clock::now();
    app.runPipeline(true);
    app.syncWithModel();
    const double pipelineSec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!app.shown) fail("the pipeline produced no result");
    if (!app.shown->error.empty()) fail(app.shown->error);
    // As the CLI says them (a self-intersecting limit surface): a headless run has no panel.
    if (app.shown->mesh)
        for (const std::string& w : app.shown->mesh->warnings) std::fprintf(stderr, "medialoop-explorer: warning: %s\n", w.c_str());
    if (pickVertex >= 0) {
        if (!app.shown->foot || pickVertex >= int(app.shown->foot->vertices.size()))
            fail("--pick-vertex " + std::to_string(pickVertex) + " is not a foot-point vertex (" +
                 std::to_string(app.shown->foot ? app.shown->foot->vertices.size() : 0) + " foot points)");
        app.pickVertex(pickVertex);
    }
    if (focusVertex >= 0 && !app.focusVertex(focusVertex))
        fail("--focus-vertex " + std::to_string(focusVertex) + " is not a control vertex");
    if (framePick && !app.framePick()) fail("--frame-pick needs a pick (--pick-vertex N)");
    // --growth-step, --eps-step: the replay layers traced the pick (or patch) as it was made.
    for (const auto& l : app.scene.layers())
        if (const std::string e = l->replayError(); !e.empty()) fail(e);
    // The slice view is an ImGui window too, and the side-by-side labels ImGui text.
    app.showUi = ui;
    const bool imgui = app.needsImGui();
    if (imgui) imguiInit(nullptr);
    std::unique_ptr<OffscreenTarget> target;
    try {
        target = std::make_unique<OffscreenTarget>(w, h, msaa);
    } catch (const std::exception& e) {
        fail(e.what());
    }
    if (msaa > 1 && target->samples() != msaa)
        std::fprintf(stderr, "medialoop-explorer: --msaa %d: the context grants %d samples\n", msaa, target->samples());
    app.settings.backgroundAlpha = transparent ? 0.0f : 1.0f;
    const auto fs = std::chrono::steady_clock::now();
    drawHeadlessFrames(app, w, h, ui);
    const std::vector<unsigned char> pixels = target->read(transparent);
    const double renderMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - fs).count();
    if (app.opt.printFrameTimes)
        std::printf("medialoop-explorer: %s; pipeline %.2f s, layers %.1f ms, frame %.1f ms, render+readback %.1f ms "
                    "(msaa %d)\n",
                    ctx.glInfo().c_str(), pipelineSec, app.scene.rebuildSeconds * 1000.0, app.avgFrameMs(), renderMs,
                    target->samples());
    // Both outputs or neither: a slice that cannot be written must not leave the PNG behind.
    try {
        std::vector<std::pair<std::string, std::string>> files;
        if (!screenshot.empty()) files.emplace_back(screenshot, encodePng(w, h, pixels));
        if (!sliceSvg.empty()) files.emplace_back(sliceSvg, app.slice.svgText(app.sliceStyle()));
        if (!evCsv.empty()) files.emplace_back(evCsv, app.scene.find("extraordinary")->tableCsv(app.shown.get(), app.scene.comparison()));
        medialoop::writeTextFiles(files);
    } catch (const std::exception& e) {
        fail(e.what());
    }
    target.reset();
    if (imgui) imguiShutdown(nullptr);
    return 0;
}

// Draws on events: after input a few frames (ImGui settles hover and layout over two or
// three), while a run or an auto-run is under way every frame, else it waits for events (with
// a timeout, to pick up a finished run) and uses no CPU. ALWAYS_REDRAW: every frame, as for
// frame-time measurements.
int runWindow(Explorer& app, int w, int h, bool vsync, int msaa, int maxFrames, const std::string& screenshot,
              bool alwaysRedraw, int pipelineNice) {
    // The pipeline's threads below this one, so that frames stay fast while a stage computes
    // (swept once a frame: TBB starts its workers with the first run).
    std::unique_ptr<WorkerPriority> lowered;
    if (pipelineNice > 0) lowered = std::make_unique<WorkerPriority>(pipelineNice);
    WindowContext win(w, h, "medialoop explorer", vsync, msaa);
    glfwSetMouseButtonCallback(win.window(), cbMouseButton);
    glfwSetCursorPosCallback(win.window(), cbCursor);
    glfwSetScrollCallback(win.window(), cbScroll);
    glfwSetKeyCallback(win.window(), cbKey);
    glfwSetCharCallback(win.window(), cbChar);
    glfwSetWindowFocusCallback(win.window(), cbFocus);
    glfwSetCursorEnterCallback(win.window(), cbCursorEnter);
    glfwSetWindowSizeCallback(win.window(), cbWindowSize);
    glfwSetFramebufferSizeCallback(win.window(), cbWindowSize);
    glfwSetWindowRefreshCallback(win.window(), cbAnyInput);
    imguiInit(win.window());  // installs no callbacks: input comes through g_input
    app.initGl();
    if (app.opt.printFrameTimes) std::printf("medialoop-explorer: %s\n", win.glInfo().c_str());
    if (!app.opt.meshPath.empty()) app.runPipeline(false);

    constexpr int kFramesAfterInput = 3;
    constexpr double kIdleTimeoutS = 0.25;
    auto lastPrint = std::chrono::steady_clock::now();
    int frame = 0, framesWanted = kFramesAfterInput;
    while (!win.shouldClose()) {
        // Queued input left over from a slow frame is the next frames' (InputQueue::takeFrame).
        const bool drawAnyway = alwaysRedraw || maxFrames > 0 || framesWanted > 0 || app.animating() || !g_input.empty();
        if (drawAnyway)
            glfwPollEvents();
        else
            glfwWaitEventsTimeout(kIdleTimeoutS);
        if (g_inputSeen) framesWanted = kFramesAfterInput;
        g_inputSeen = false;
        if (!drawAnyway && framesWanted == 0 && !app.animating()) continue;  // woke by the timeout
        const auto workStart = std::chrono::steady_clock::now();
        if (lowered) lowered->sweep();
        app.tick();
        app.syncWithModel();
        app.ensureComparison();
        int fw, fh;
        win.framebufferSize(fw, fh);
        if (fw <= 0 || fh <= 0) {
            glfwWaitEvents();
            continue;
        }
        // This frame's input, first to ImGui (its frame decides whether a press is the panel's),
        // then to the 3D view.
        const std::vector<InputEvent> events = g_input.takeFrame();
        const bool imgui = app.needsImGui();
        if (imgui) imguiNewFrame(win.window(), fw, fh, 0, &g_input.state(), &events);
        {
            int ww, wh;
            glfwGetWindowSize(win.window(), &ww, &wh);
            const float sx = ww > 0 ? float(fw) / float(ww) : 1.0f, sy = wh > 0 ? float(fh) / float(wh) : 1.0f;
            const bool uiMouse = imgui && ImGui::GetIO().WantCaptureMouse;
            const bool uiKeys = imgui && ImGui::GetIO().WantCaptureKeyboard;
            for (const InputEvent& e : events) app.handleInput(e, uiMouse, uiKeys, sx, sy, fw, fh);
        }
        app.renderScene(fw, fh);
        if (imgui) {
            if (app.showUi) app.drawPanel(fw, fh);
            app.drawSliceView(fw, fh);
            app.drawViewLabels(fw, fh);
            app.drawReadout(fw, fh);
            app.drawLegend(fw, fh);
            imguiRender();
        }
        ++frame;
        framesWanted = std::max(0, framesWanted - 1);
        const bool lastFrame = maxFrames > 0 && frame >= maxFrames;
        if (app.wantsScreenshot || (lastFrame && !screenshot.empty())) {
            app.saveScreenshot(lastFrame && !screenshot.empty() ? screenshot : std::string(), fw, fh);
            app.wantsScreenshot = false;
            framesWanted = kFramesAfterInput;  // the panel shows where the file went
        }
        win.swap();
        const auto now = std::chrono::steady_clock::now();
        app.recordFrame(std::chrono::duration<double, std::milli>(now - workStart).count());
        if (app.opt.printFrameTimes && now - lastPrint > std::chrono::seconds(1)) {
            lastPrint = now;
            std::string stage = "idle";
            for (const auto& s : app.model.stages())
                if (!s.done) stage = s.name + " " + std::to_string(int(s.fraction * 100)) + "%";
            std::printf("frame-times: avg %.2f ms max %.2f ms render %.2f ms pipeline %s (%d threads niced)\n",
                        app.avgFrameMs(), app.maxFrameMs(), app.lastRenderMs, app.model.busy() ? stage.c_str() : "idle",
                        lowered ? lowered->threadsLowered() : 0);
            std::fflush(stdout);
        }
        if (lastFrame) break;
    }
    imguiShutdown(win.window());
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App cli{"medialoop-explorer: medial axis and lfs of Loop subdivision limit surfaces"};
    ExplorerOptions opt;
    std::string meshPos, meshOpt, size = "1280x800", screenshot, layerList, clip;
    bool headless = false, ui = false, vsync = true, noCache = false;
    int pickVertex = -1, frames = 0, msaa = 0;  // MSAA is costly on llvmpipe; --msaa 4 on a GPU
    cli.add_option("mesh", meshPos, "Control mesh (OBJ, OFF, PLY, STL)");
    cli.add_option("--mesh", meshOpt, "Control mesh (same as the positional argument)");
    cli.add_flag("--headless", headless, "Render offscreen through OSMesa, write --screenshot, exit");
    std::string batch;
    cli.add_option("--batch", batch,
                   "Headless: render every job of this JSON file (meshes x layer sets x cameras, turntables) "
                   "in one process; PNGs into --output-dir or the file's output_dir");
    bool transparent = false;
    cli.add_flag("--transparent", transparent, "Headless: transparent background (alpha 0 in the PNG)");
    cli.add_option("--layers", layerList, "Comma-separated visible layers: " + Scene::knownLayerNames());
    auto* camOpt = cli.add_option("--camera", opt.cameraPath, "Camera JSON (loaded at start if given; Save/Load in the panel)");
    std::string upAxis;
    auto* upOpt = cli.add_option("--up", upAxis, "Up axis of the orbit camera: x, y or z (default z; a camera file's own)");
    cli.add_option("--size", size, "Framebuffer size WIDTHxHEIGHT")->capture_default_str();
    cli.add_option("--screenshot", screenshot, "PNG to write (headless: after the pipeline; window: after --frames)");
    cli.add_flag("--ui", ui, "Headless: draw the ImGui panel into the image too");
    using medialoop::cli::rangeOf;
    cli.add_option("--level", opt.params.level, "l: foot-point tessellation level")
        ->check(rangeOf(medialoop::kFootLevel))
        ->capture_default_str();
    cli.add_option("--singular-rings", opt.params.singularRings,
                   "Foot-point rings toward singular EVs (valence 3, >= 7); 0: uniform foot points")
        ->check(rangeOf(medialoop::kSingularRings))
        ->capture_default_str();
    cli.add_option("--start-level", opt.params.startLevel, "l': Newton start values")
        ->check(rangeOf(medialoop::kStartLevel))
        ->capture_default_str();
    cli.add_option("--tol-exp", opt.params.tolExp, "m: tau_mesh = D 10^-m")->check(rangeOf(medialoop::kTolExp))->capture_default_str();
    cli.add_option("--eps", opt.params.eps, "eps in (0, 1]")->check(medialoop::cli::epsRange())->capture_default_str();
    cli.add_option("--approx-level", opt.params.approxLevelSmooth, "Bfr approximation level")
        ->check(rangeOf(medialoop::kApproxLevel))
        ->capture_default_str();
    std::string evaluator = "bfr", criterion = "tight", method = "smooth";
    medialoop::cli::addEvaluatorOption(&cli, evaluator);
    medialoop::cli::addCriterionOption(&cli, criterion);
    medialoop::cli::addMethodOption(&cli, method);
    medialoop::cli::addLfsAccuracyOptions(&cli, opt.params.lfsErrorTarget, opt.params.nearFocalAccuracy);
    cli.add_option("--display-level", opt.displayLevel, "Tessellation level of the displayed surface")
        ->capture_default_str();
    cli.add_option("--threads", opt.threads, "Pipeline threads (0: all cores)")
        ->check(medialoop::cli::nonNegativeNumber())
        ->capture_default_str();
    cli.add_option("--pick-vertex", pickVertex, "Show the medial spheres of this foot-point vertex")
        ->check(medialoop::cli::nonNegativeNumber());
    int focusVertex = -1;
    cli.add_option("--focus-vertex", focusVertex,
                   "Headless: frame and pick this control vertex, as a click on its EV-panel row does")
        ->check(medialoop::cli::nonNegativeNumber());
    float outerBox = 1.5f;
    cli.add_option("--outer-box", outerBox, "Outer MA is clipped to this multiple of the bounding box")->capture_default_str();
    cli.add_option("--clip", clip, "Clipping plane AZIMUTH,ELEVATION,OFFSET");
    std::string overlay;
    cli.add_option("--overlay", overlay,
                   "Mesh file (OBJ, OFF, PLY, STL) to show as the overlay layer, e.g. a remesh, rates or sample "
                   "output; layer 'overlay' (with edges) or 'overlay-shaded'");
    bool legendFlag = false;
    cli.add_flag("--legend", legendFlag,
                 "Headless: draw the visible layers' legends (colour bars with units, marker swatches) into the "
                 "picture (the window shows them unless unticked in the panel)");
    cli.add_option("--balls-b", opt.ballsB,
                   "Side by side: run B's ball count when it is to differ from A's (--balls); the panel then edits "
                   "one run at a time")
        ->check(CLI::Range(1, 2000));
    std::string evTable, evTableCsv;
    cli.add_option("--ev-table", evTable,
                   "The EV panel's table filtered and sorted, e.g. valence=9,curvature=unbounded,status=singular,"
                   "sort=in-desc (keys valence, curvature, status, sort; as the panel's filter row and headers)");
    cli.add_option("--ev-table-csv", evTableCsv,
                   "Headless: also write the EV table as --ev-table filters and sorts it (CSV, radii in D)");
    bool readout = false;
    cli.add_flag("--readout", readout,
                 "Draw the picked sphere's readout (foot, patch, u, v, radii, lfs) as a text box in the 3D view");
    std::string growthSide;
    int growthStep = 0, epsPatch = -1, epsStep = 0;
    auto* growthSideOpt = cli.add_option(
        "--growth-side", growthSide, "Layer 'growth': replay the picked foot point's inner or outer sphere search (inner|outer)");
    auto* growthStepOpt =
        cli.add_option("--growth-step", growthStep, "Layer 'growth': show this step of the search (-1: the sphere found)");
    auto* epsPatchOpt =
        cli.add_option("--eps-patch", epsPatch, "Layer 'eps-replay': replay this patch's eps-recursion (default: the pick's)");
    auto* epsStepOpt = cli.add_option("--eps-step", epsStep, "Layer 'eps-replay': show this step of the recursion (-1: the last)");
    int balls = 0;
    cli.add_option("--balls", balls, "Layer 'balls': show this many inner medial balls (the union of balls)")
        ->check(CLI::Range(1, 2000));
    int matSpheres = 0;
    cli.add_option("--mat-spheres", matSpheres,
                   "Layer 'medial-mesh' as 'mat': the inner medial mesh simplified to this many spheres, with its envelope")
        ->check(CLI::Range(10, 5000));
    bool slice = false;
    int sliceDiscs = SliceView{}.discCount;
    cli.add_flag("--slice", slice, "Open the slice view: the section by the clipping plane (set by --clip), in 2D");
    cli.add_option("--slice-discs", sliceDiscs, "Slice view: medial discs at this many foot points near the plane")
        ->check(CLI::Range(0, 1000))
        ->capture_default_str();
    std::string sliceSvg;
    cli.add_option("--slice-svg", sliceSvg, "Headless: also write the slice view's figure as SVG");
    cli.add_flag("--no-cache", noCache, "Do not read or write the medial-axis cache");
    cli.add_flag("--print-frame-times", opt.printFrameTimes, "Print frame times to stdout (once a second)");
    cli.add_flag("--no-timings", opt.hideTimings, "Panel shows no times (reproducible screenshots)");
    cli.add_flag("--compare", opt.compare,
                 "Also run B, the other evaluator or --compare-with (EV panel radii; on by itself for lfs-diff)");
    std::string compareWith;
    cli.add_option("--compare-with", compareWith,
                   "Run B changes these of the shown parameters: KEY=VALUE,... with keys level, evaluator, "
                   "approx-level, method, eps, criterion (implies --compare)");
    cli.add_flag("--side-by-side", opt.sideBySide,
                 "The 3D view split: the shown run left, run B right, one camera (implies --compare)");
    bool framePickFlag = false;
    cli.add_flag("--frame-pick", framePickFlag, "Headless: frame the camera on the picked foot point and its spheres");
    std::vector<std::string> opacities;
    cli.add_option("--opacity", opacities, "Layer opacity LAYER=F, e.g. --opacity surface=0.4 (repeatable)");
    cli.add_flag("!--no-vsync", vsync, "Window: do not wait for vertical sync");
    cli.add_option("--msaa", msaa, "Multisample anti-aliasing samples (0: off); headless: a multisampled framebuffer "
                                  "resolved before readback")
        ->check(CLI::Range(0, 64))
        ->capture_default_str();
    int pipelineNice = 10;
    cli.add_option("--pipeline-nice", pipelineNice,
                   "Window: run the pipeline's threads at this nice value, below the UI thread's (0: as the UI)")
        ->check(CLI::Range(0, 19))
        ->capture_default_str();
    bool alwaysRedraw = false;
    cli.add_flag("--always-redraw", alwaysRedraw,
                 "Window: draw every frame even when nothing changes (frame-time measurements)");
    auto* outputDirOpt =
        cli.add_option("--output-dir", opt.outputDir,
                       "Window: folder of P screenshots, OBJ exports, saved cameras; --batch: folder of the PNGs")
            ->capture_default_str();
    cli.add_option("--frames", frames, "Window: exit after this many frames (0: run until closed)");
    cli.add_option("--shader-dir", opt.shaderDir, "GLSL folder")->capture_default_str();
    cli.add_option("--assets-dir", opt.assetsDir, "Folder listed in the panel's asset list")->capture_default_str();
    // The panel's level goes to 32: on a large control mesh that is tens of millions of foot
    // points; the run says so instead of starting.
    opt.params.maxFootPoints = long(medialoop::kEpsTriangleLimit);
    opt.params.maxEpsTriangles = medialoop::kEpsTriangleLimit;  // the eps and rates layers, as the CLI's --eps
    try {
        cli.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return cli.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return cli.exit(e);
    } catch (const CLI::ParseError& e) {
        fail(e.what());
    }

    try {
        if (!meshPos.empty() && !meshOpt.empty() && meshPos != meshOpt) throw InputError("two different meshes given");
        opt.meshPath = meshOpt.empty() ? meshPos : meshOpt;
        opt.params.evaluator = medialoop::LimitSurface::parseEvaluator(evaluator);
        opt.params.criterion = medialoop::parseEpsCriterion(criterion);
        opt.params.method = medialoop::parseMedialMethod(method);
        opt.compareWith = parseComparisonSpec(compareWith);
        if (!opt.compareWith.empty() || opt.sideBySide) opt.compare = true;
        if (noCache) opt.params.useCache = false;
        int w = 0, h = 0;
        parseSize(size, w, h);
        if (opt.displayLevel < 1 || opt.displayLevel > 64) throw InputError("--display-level must be in [1, 64]");
        Explorer app(opt);
        if (!clip.empty()) parseClipPlane(clip, app.settings.clip);
        app.slice.open = slice;
        app.slice.discCount = sliceDiscs;
        if (!(outerBox >= 1.0f)) throw InputError("--outer-box must be >= 1");
        app.settings.outerBoxScale = outerBox;
        if (!layerList.empty()) app.scene.applyLayerList(layerList);  // before --opacity
        if (balls > 0) app.scene.find("balls")->setCount(balls);
        if (matSpheres > 0) app.scene.find("medial-mesh")->setCount(matSpheres);
        if (!evTable.empty()) app.scene.find("extraordinary")->setTable(evTable);
        // The replays (growth, eps-replay layers): checked against the trace once it is computed.
        if (growthSideOpt->count() > 0 || growthStepOpt->count() > 0) {
            if (growthSideOpt->count() > 0 && growthSide != "inner" && growthSide != "outer")
                throw InputError("--growth-side must be inner or outer, got '" + growthSide + "'");
            if (growthStep < -1)
                throw InputError("--growth-step must be a step number or -1 for the last, got " + std::to_string(growthStep));
            app.scene.find("growth")->setReplay(growthSide == "outer" ? 1 : -1, growthStep);
        }
        if (epsPatchOpt->count() > 0 || epsStepOpt->count() > 0) {
            if (epsPatchOpt->count() > 0 && epsPatch < 0)
                throw InputError("--eps-patch must be a patch number >= 0, got " + std::to_string(epsPatch));
            if (epsStep < -1)
                throw InputError("--eps-step must be a step number or -1 for the last, got " + std::to_string(epsStep));
            app.scene.find("eps-replay")->setReplay(epsPatch, epsStep);
        }
        app.readout = readout;
        app.legend = legendFlag || !headless;  // the window draws them; pictures when asked
        if (!overlay.empty()) {
            // Headless, a bad file is an error like any bad input; the window opens anyway and
            // the layer's row says what is wrong with the file.
            const std::string error = app.scene.find("overlay")->openFile(overlay);
            if (!error.empty()) {
                if (headless) throw InputError(error);
                std::fprintf(stderr, "medialoop-explorer: %s\n", error.c_str());
                app.status = error;  // and in the panel (the layer's row too)
                app.statusIsError = true;
            }
        }
        for (const std::string& o : opacities) {
            const auto eq = o.find('=');
            bool ok = false;
            if (eq != std::string::npos) {
                const std::string name = o.substr(0, eq);
                char* end = nullptr;
                const float f = std::strtof(o.c_str() + eq + 1, &end);
                if (Layer* l = app.scene.find(name); l && end && *end == 0 && f > 0 && f <= 1) l->opacity = f, ok = true;
            }
            if (!ok) throw InputError("--opacity must be LAYER=F with F in (0, 1], got '" + o + "'");
        }
        if (camOpt->count() > 0) {
            app.opt.cameraFromFile = true;
            if (headless || std::ifstream(opt.cameraPath)) app.camera.load(opt.cameraPath);
            else app.opt.cameraFromFile = false;  // window: a new file, written by Save camera
        }
        if (upOpt->count() > 0) app.camera.up = Camera::parseUp(upAxis);
        if (!batch.empty()) {
            if (!headless) throw InputError("--batch needs --headless");
            if (!opt.meshPath.empty() || !screenshot.empty() || !layerList.empty() || !evTableCsv.empty())
                throw InputError("--batch takes the meshes, layers and file names from the jobs file");
            BatchOptions b;
            b.jobsPath = batch;
            b.base = app.opt;
            if (outputDirOpt->count() > 0) b.outputDir = opt.outputDir;
            b.width = w;
            b.height = h;
            b.msaa = msaa;
            b.transparent = transparent;
            HeadlessContext ctx(16, 16);  // every job renders into its own OffscreenTarget
            return runBatch(b);
        }
        if (!evTableCsv.empty() && !headless) throw InputError("--ev-table-csv needs --headless");
        if (headless) {
            if (opt.meshPath.empty()) throw InputError("--headless needs a mesh (--mesh M)");
            if (screenshot.empty()) throw InputError("--headless needs --screenshot out.png");
            if (!sliceSvg.empty() && !slice) throw InputError("--slice-svg needs --slice");
            return runHeadless(app, w, h, screenshot, ui, pickVertex, focusVertex, framePickFlag, sliceSvg, msaa,
                               transparent, evTableCsv);
        }
        return runWindow(app, w, h, vsync, msaa, frames, screenshot, alwaysRedraw, pipelineNice);
    } catch (const InputError& e) {
        fail(e.what());
    } catch (const std::exception& e) {
        fail(e.what());
    }
}
