#pragma once
// Application state shared by the window and headless modes: pipeline model, scene
// (layers), renderer, camera, panel state, input handling.
#include "Camera.h"
#include "ComparisonSpec.h"
#include "DataDirs.h"
#include "FrameTimes.h"
#include "InputQueue.h"
#include "Model.h"
#include "RunParameters.h"
#include "Renderer.h"
#include "SliceView.h"
#include "layers/Scene.h"

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

struct GLFWwindow;

namespace explorer {

// The pipeline's defaults, plus the patch BVH on every run: the growth replay traces the
// picked sphere's search also when the spheres came from the cache.
inline medialoop::PipelineParams explorerParams() {
    medialoop::PipelineParams p;
    p.needPatchBvh = true;
    return p;
}

struct ExplorerOptions {
    std::string meshPath;
    std::string cameraPath = "camera.json";
    bool cameraFromFile = false;
    std::string shaderDir = defaultShaderDir();  // installed share/ first, then the source tree
    std::string assetsDir = defaultAssetsDir();
    // Window: P, Export OBJ and Save camera write numbered files (OutputNames.h) here.
    std::string outputDir = ".";
    int displayLevel = 8;
    medialoop::PipelineParams params = explorerParams();
    int threads = 0;
    bool printFrameTimes = false;
    bool hideTimings = false;  // panel shows no times (reproducible --ui screenshots)
    // Also run the comparison run B (Explorer::comparison): the shown parameters changed by
    // COMPAREWITH, the other evaluator when that is empty. For the EV panel's second radii, the
    // lfs-difference map and the side-by-side view; on by itself when a shown layer needs it.
    bool compare = false;
    ComparisonSpec compareWith;
    // The 3D view split in two: A (the shown run) left, B right, one camera, the same layers
    // and colour ranges, each half labelled with its run's parameters.
    bool sideBySide = false;
    // Side by side: B's ball count when it is to differ from A's (--balls-b; 0: as A's). Sets
    // linkRuns off.
    int ballsB = 0;
    // Side by side: the panel's edits (visibility, colourings, counts) apply to both runs'
    // scenes; off: to the run chosen in the panel only (Explorer::panelEditsB).
    bool linkRuns = true;
};

class Explorer {
public:
    explicit Explorer(ExplorerOptions options);

    // After a context is current: shaders, GPU objects.
    void initGl();
    // Starts the pipeline on the current options (background in the window), and the
    // comparison run when it is wanted.
    void runPipeline(bool synchronous);
    // The comparison checkbox (or side by side) is on. A layer that shows the comparison
    // (lfs-diff) ticks it when it is switched on (noteComparisonWish), but never runs B with
    // the box unticked.
    bool comparisonWanted() const { return opt.compare || opt.sideBySide; }
    void noteComparisonWish();
    // The comparison result that belongs to the shown run: B's parameters are exactly
    // comparisonParams(A's) (not an older B of other parameters, which a level change left
    // paired with the new A and flipped the difference's labels); null otherwise or when off.
    std::shared_ptr<const medialoop::PipelineResult> pairedComparison() const;
    // Starts the comparison run of the shown result if it is wanted and not yet run for it
    // (a layer switched to the difference map after the run); window mode, once a frame.
    void ensureComparison();
    // Starts a rerun of the shown result with the tessellation rates or the eps-sampling when a
    // visible layer shows them and the shown run has none (a layer switched to the rate
    // colouring, the eps layer ticked); every other stage is reused. Once a frame in the
    // window, from tick().
    void ensureOnDemandStages();
    // What the comparison model runs for a shown run with PARAMS (ComparisonSpec.h).
    medialoop::PipelineParams comparisonParams(const medialoop::PipelineParams& params) const {
        return explorer::comparisonParams(params, opt.compareWith, opt.sideBySide);
    }
    // Side by side and B has geometry to show: the 3D view is split.
    bool splitView() const {
        return opt.sideBySide && sceneB.hasGeometry && scene.comparison() && sceneB.result() == scene.comparison() &&
               sceneB.rebuiltWith() == shown.get();
    }
    // Side by side: B's scene rebuilt from the paired comparison run whenever it or A changed,
    // also when side by side is ticked after both runs finished (B showed an old run's state).
    void syncSceneB();
    // The scene the panel's layer rows edit: B's when side by side, unlinked and B chosen.
    Scene& editedScene() { return splitView() && !opt.linkRuns && panelEditsB ? sceneB : scene; }
    bool panelEditsB = false;
    // Display tessellation level: recomputed (with its lfs) by the worker from the shown
    // result's parameters.
    void setDisplayLevel(int level);
    // The panel's parameters as a run would use them (mesh field, display level).
    medialoop::PipelineParams editedParams() const;
    // The panel's parameters differ from those of the shown result (or nothing was run yet):
    // the view is out of date until Run.
    bool parametersStale() const;
    // Once a frame in the window: auto-run (debounced) when the parameters changed.
    void tick();
    // Something will change without input (a run, a debounced auto-run, a new snapshot):
    // the window keeps drawing instead of waiting for events.
    bool animating() const;
    // Re-uploads layers when the model's generation changed; true if it did.
    bool syncWithModel();
    // Renders the scene (and the panel when UI is on: the caller wraps the ImGui frame).
    void renderScene(int w, int h);
    // Left edge of the 3D view: right of the panel when the panel is shown.
    int sceneX(int w) const { return showUi && w > 2 * kPanelWidth ? kPanelWidth : 0; }
    // Right edge of the 3D view: left of the slice view when it is open.
    int sceneRight(int w, int h) const { return slice.open ? std::max(sceneX(w) + 16, w - slice.width(w, h) - 16) : w; }
    // Side by side: where the 3D view splits into A (left) and B (right).
    int splitX(int w, int h) const { return (sceneX(w) + sceneRight(w, h)) / 2; }
    // Side by side: "A: l = 8, bfr, ..." over each half (ImGui foreground draw list).
    void drawViewLabels(int w, int h);
    // --readout (figures): the visible layers' readout lines (Layer::readout, the picked
    // sphere's values) as a small text box at the bottom left of the 3D view (ImGui foreground
    // draw list, also without the panel).
    bool readout = false;
    void drawReadout(int w, int h);
    // Legends of the visible layers (colour bars with units, marker swatches) drawn in the 3D
    // view, top right (LegendOverlay.h), with or without the panel: on in the window, --legend
    // or the batch key "legend" headless.
    bool legend = false;
    void drawLegend(int w, int h);
    // Some ImGui drawing besides the panel: the frame needs an ImGui pass.
    bool needsImGui() const { return showUi || slice.open || splitView() || readout || legend; }
    static constexpr int kPanelWidth = 366;
    void drawPanel(int w, int h);  // ImGui calls; Panel.cpp
    void comparisonControls();     // the panel's run-B rows
    // The slice view's window (ImGui), when open; its plane is the clipping plane's (also
    // when clipping is off).
    void drawSliceView(int w, int h);
    medialoop::Plane slicePlane() const;
    SliceStyle sliceStyle() const;  // colours, D, outer box, plane label
    void pickAt(float px, float py, int w, int h);
    void pickVertex(int v);
    // Camera onto a box of +-kFocusFraction D around control vertex V's limit point (foot
    // vertex V: the foot tessellation lists the control vertices first), from the current
    // direction, and picks it; the home view (R) stays the scene's. False if V is no vertex.
    bool focusVertex(int v);
    static constexpr float kFocusFraction = 0.03f;
    // Camera onto the picked foot point and its bounded maximal spheres, from the current
    // direction (key C, the readout's *frame* button, --frame-pick); false without a pick.
    bool framePick();
    // Side by side: B picks the foot point of its own run nearest to A's picked one.
    void syncPickToB();
    // PATH empty: the next free OutputNames name in opt.outputDir.
    void saveScreenshot(const std::string& path, int w, int h);
    void exportObj();
    void saveCamera();
    void loadCamera();
    void notify(const std::string& msg, bool error = false);

    // Input (window mode), in window pixels.
    void onMouseButton(int button, bool down, float x, float y, bool shift);
    void onCursor(float x, float y, int viewportH);
    void onScroll(float dy);
    void onKey(int key, bool ctrl);
    bool wantsScreenshot = false;
    // One queued event (InputQueue.h), in window coordinates: UI_MOUSE / UI_KEYS, the ImGui
    // frame of these events wants the mouse / keyboard (a press over the panel, typing in a
    // field). A left press and release less than 3 pixels apart in the 3D view pick; SX, SY scale
    // window to framebuffer pixels, FW x FH the framebuffer.
    void handleInput(const InputEvent& e, bool uiMouse, bool uiKeys, float sx, float sy, int fw, int fh);

    // Frame timing.
    // WORK_MS: the frame's time on the main thread, without the wait for events.
    void recordFrame(double workMs);
    double avgFrameMs() const;  // over the last second (FrameTimes)
    double maxFrameMs() const;
    double lastRenderMs = 0;

    ExplorerOptions opt;
    Model model;
    Model comparison;  // run B: the shown parameters changed by opt.compareWith
    Scene scene;
    Scene sceneB;  // B's layers for the side-by-side view; their settings follow SCENE's
    Renderer renderer;
    Camera camera;
    RenderSettings settings;
    SliceView slice;
    std::shared_ptr<const medialoop::PipelineResult> shown;
    std::uint64_t shownGeneration = ~0ull;
    std::shared_ptr<const medialoop::PipelineResult> shownComparison;
    std::uint64_t shownComparisonGeneration = ~0ull;
    std::unique_ptr<medialoop::PipelineParams> requestedComparison;  // last comparison started
    std::unique_ptr<medialoop::PipelineParams> requested;  // last run started (Run, auto-run, display level)
    AutoRun autoRun;
    bool framedOnce = false;
    bool showUi = true;
    std::string status;  // last message shown in the panel
    bool statusIsError = false;
    std::vector<std::string> assets;
    void scanAssets();
    char meshPathBuf[1024] = {};
    bool runAfterPanel = false;  // a panel choice (an asset) that runs at once

private:
    bool dragging_[3] = {false, false, false};
    bool scenePress_[3] = {false, false, false};  // the press of this button went to the 3D view
    double pressX_ = 0, pressY_ = 0;               // where the left button went down
    float lastX_ = 0, lastY_ = 0;
    FrameTimes frames_;
    void startComparison(const medialoop::PipelineParams& params, bool synchronous);
    std::string comparisonWhy() const;
    bool sceneWantedComparison_ = false;
    const medialoop::PipelineResult* lastPaired_ = nullptr;
    bool lastWanted_ = false;
};

}  // namespace explorer
