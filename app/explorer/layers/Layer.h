#pragma once
// One layer of the explorer (as Polyscope's structures and quantities): a unit that builds
// its GPU data from a PipelineResult (only when its inputs changed), draws it in the
// renderer's passes and shows its own panel UI. Every layer is one file in layers/ plus one
// line in the registry table (layers/Registry.cpp), which fixes the --layers keys, the
// panel's order, the defaults and the draw order within each pass.
#include "GpuMesh.h"
#include "Legend.h"

#include "medialoop/pipeline/Pipeline.h"

#include <glm/glm.hpp>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace explorer {

class Scene;

// A layer's registry line: name, panel label and defaults.
struct LayerSpec {
    const char* key;    // --layers and --opacity name
    const char* label;  // panel label
    bool visible;
    glm::vec3 color;
    float opacity;        // the first look (no --layers)
    float listedOpacity;  // when named in --layers
};

// The renderer's passes, in this order; within a pass the visible layers draw in registry
// order. Surfaces runs twice: opaque layers first, then transparent ones (no depth writes).
enum class DrawPass {
    Surfaces,    // triangle meshes (polygon offset on)
    Wireframes,  // thin mesh edges over the surfaces
    Features,    // control-mesh lines and vertex markers, over the wireframes
    Overlay,     // pick markers
};

struct MeshStyle {
    int colorMode = 0;       // 0: the colour given, 1: vertex colour, 2: viridis of the vertex scalar,
                             // 3: zebra stripes (reflection lines), 4: isophotes (shaders/mesh.frag)
    float stripes = 8.0f;    // colour modes 3, 4: stripe pairs
    bool flat = false;       // face normals from derivatives, facing the viewer (MA soups)
    bool boxClip = false;    // discard outside the outer-MA box
    float scalarMin = 0.0f, scalarMax = 1.0f;  // colour mode 2
    bool scalarLog = false;
    glm::mat4 model{1.0f};
};

struct LineStyle {
    int colorMode = 0;       // 0: the colour given, 1: vertex colour
    float pointSize = 1.0f;  // GL_POINTS meshes
    bool roundPoints = false;
    float depthBias = 1e-3f;  // towards the eye, fraction of the distance
};

// What layers draw with; the Renderer implements it for the current frame.
class DrawContext {
public:
    virtual ~DrawContext() = default;
    virtual void mesh(const GpuMesh& m, const glm::vec3& color, float opacity, const MeshStyle& style) = 0;
    virtual void lines(const GpuMesh& m, const glm::vec3& color, float opacity, const LineStyle& style) = 0;
    // Balls as sphere impostors (GpuSpheres: per-fragment ray cast, correct depth), each in
    // its own colour, nearest first.
    virtual void spheres(const GpuSpheres& s, float opacity) = 0;
    float pointSize = 9.0f;  // marker size (RenderSettings::pointSize)
};

// What the panel hooks may use besides the layer itself.
struct PanelContext {
    const medialoop::PipelineResult* shown = nullptr;  // may be null
    // The comparison run: the same parameters with the other evaluator (Explorer::comparison),
    // null when off or not yet computed; may be behind SHOWN (other parameters).
    const medialoop::PipelineResult* comparison = nullptr;
    bool hideTimings = false;
    int displayLevel = 0;                   // the requested display tessellation level
    std::function<void(int)> setDisplayLevel;  // recomputes the display tessellation (worker)
    std::function<void(int)> focusVertex;  // Explorer::focusVertex: frame and pick a control vertex
    std::function<void()> framePick;       // Explorer::framePick: frame the picked foot point
};

class Layer {
public:
    explicit Layer(const LayerSpec& spec)
        : visible(spec.visible),
          color(spec.color),
          opacity(spec.opacity),
          listedOpacity(spec.listedOpacity),
          key_(spec.key),
          label_(spec.label) {}
    virtual ~Layer() = default;
    Layer(const Layer&) = delete;
    Layer& operator=(const Layer&) = delete;

    const char* key() const { return key_; }
    const char* label() const { return label_; }
    bool transparent() const { return opacity < 0.999f; }

    bool visible;
    glm::vec3 color;
    float opacity;
    const float listedOpacity;  // Scene::applyLayerList's opacity (the registry's column)
    bool available = false;  // has data (the panel greys it out otherwise)

    // --- command line ---------------------------------------------------------------
    // Other --layers names that switch this layer on in a particular mode ("lfs" for the
    // surface), listed after key() in the error message.
    virtual std::vector<std::string> aliases() const { return {}; }
    virtual void applyAlias(const std::string& /*name*/) {}
    // True while the layer shows something of the comparison run (Scene::comparison()), so
    // that the explorer computes it.
    virtual bool wantsComparison() const { return false; }
    // True while the layer shows the per-patch tessellation rates (PipelineResult::rates), so
    // that the explorer has the worker compute them.
    virtual bool wantsRates() const { return false; }
    // True while the layer shows the eps-sampling (PipelineResult::eps): the worker runs the
    // sampling only then (PipelineParams::computeSampling), the costliest stage on most meshes.
    virtual bool wantsSampling() const { return false; }
    // While the layer shows the medial mesh (PipelineResult::medialMeshInner...): the sphere
    // count it is simplified to (PipelineParams::medialMeshSpheres), 0 for the full mesh alone;
    // -1 (not shown) otherwise.
    virtual int wantsMedialMesh() const { return -1; }
    // A layer that shows a file (the overlay): reads PATH and shows it; the error line, or
    // empty on success. Needs no GL context (the upload waits for the next build or frame).
    virtual std::string openFile(const std::string& path) { return std::string("layer '") + key_ + "' shows no file: " + path; }
    // A layer that shows N of something (the medial balls, --balls N): shows N from now on;
    // false if the layer has no count. Needs no GL context.
    virtual bool setCount(int /*n*/) { return false; }
    // A replay layer (growth, eps-replay; --growth-side/--growth-step, --eps-patch/--eps-step):
    // shows trace WHICH (the sphere's side -1 / +1; a patch, -1 for the pick's) at STEP (-1: the
    // last) once there is a result to trace, and switches itself on; false if the layer has no
    // replay. replayError(): what was wrong with the request once applied, empty if nothing.
    virtual bool setReplay(int /*which*/, int /*step*/) { return false; }
    virtual std::string replayError() const { return {}; }
    // Window: true while the layer plays by itself (a replay's play button), so that the window
    // keeps drawing; tick() once a frame advances it.
    virtual bool playing() const { return false; }
    virtual void tick() {}

    // A layer with a table (the EV panel; --ev-table, batch "ev_table"): filters and sorts it by
    // SPEC (EvTable.h, parseEvTableSpec) from now on; false if the layer has no table. Throws
    // medialoop::InputError on a bad SPEC. Needs no GL context.
    virtual bool setTable(const std::string& /*spec*/) { return false; }
    // That table as the panel shows it (filtered, sorted) as CSV (--ev-table-csv), with the
    // comparison run's columns when COMPARISON is given; empty if the layer has no table.
    virtual std::string tableCsv(const medialoop::PipelineResult* /*shown*/,
                                 const medialoop::PipelineResult* /*comparison*/) const { return {}; }

    // A layer that shows N of something: that N, -1 if the layer has no count.
    virtual int count() const { return -1; }

    // Side by side: each run's scene owns its layers' state (what its run computed: approx
    // level, Gregory footprint, lfs, picks, and the user's choices). Two hooks copy between the
    // two scenes' layers of the same kind (OTHER):
    // copyChoices: the user's choices (colouring, stripes, ball count, ...), when the panel's
    // edits apply to both runs (Scene::copyChoicesFrom); visibility, colour and opacity are
    // copied by the scene. Never anything computed from a run.
    virtual void copyChoices(const Layer& /*other*/) {}
    // shareRanges: the colour ranges only (lfs range and log, difference and curvature ranges),
    // every frame from A to B, so that equal colours mean equal values in both halves.
    virtual void shareRanges(const Layer& /*other*/) {}

    // What the layer's colours mean, for a legend drawn in the 3D view and in pictures
    // (LegendOverlay.h), also without the panel: a colour bar with its range and units, or
    // marker swatches. Empty when the layer shows no mapped colour.
    virtual std::vector<Legend> legends() const { return {}; }

    // --- data -----------------------------------------------------------------------
    // Called with every new snapshot, in registry order: rebuild what depends on changed
    // inputs only (each pipeline stage publishes a snapshot sharing the earlier objects).
    virtual void build(const medialoop::PipelineResult& r, const Scene& scene) = 0;
    // The layer's part of the scene box (camera framing, clipping plane), if any.
    virtual bool bounds(glm::vec3& /*lo*/, glm::vec3& /*hi*/) const { return false; }
    // After build() of every layer and whenever the picked foot point changes.
    virtual void picked(const medialoop::PipelineResult& /*r*/, const Scene& /*scene*/) {}
    // Writes the layer's geometry to PREFIX-<name>.obj; the number of files written.
    virtual int exportObj(const std::string& /*prefix*/, const medialoop::PipelineResult& /*r*/) const { return 0; }

    // --- drawing --------------------------------------------------------------------
    // Called for visible layers only.
    virtual void draw(DrawPass pass, DrawContext& ctx, const Scene& scene) const = 0;

    // --- panel (ImGui) --------------------------------------------------------------
    virtual bool hasOpacitySlider() const { return false; }  // in its row of the layer list
    virtual void panelRow(PanelContext&) {}         // under its row in the layer list
    virtual void panelSettings(PanelContext&) {}    // after the layer list
    virtual void panelSection(PanelContext&) {}     // its own header after "Layers"
    virtual void panelStatistics(PanelContext&) {}  // lines under "Statistics"
    // Short lines for a figure's readout box (--readout, Explorer::drawReadout): what the
    // layer shows of the pick; empty if nothing.
    virtual std::vector<std::string> readout() const { return {}; }

private:
    const char* key_;
    const char* label_;
};

// The registry (layers/Registry.cpp): one new layer of each registered kind, in order.
std::vector<std::unique_ptr<Layer>> createLayers();

}  // namespace explorer
