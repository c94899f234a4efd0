#pragma once
// The layers of the explorer (created from the registry, in its order) and what they share:
// the scene box, the picked foot point, cached spatial locators of the pipeline's
// tessellations. Explorer, Renderer and Panel see layers only through this class and the
// Layer interface.
#include "PickAnchor.h"
#include "layers/Layer.h"

#include "medialoop/surface/TessellationLocator.h"

#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace explorer {

class SliceView;

class Scene {
public:
    Scene();
    ~Scene();
    Scene(const Scene&) = delete;
    Scene& operator=(const Scene&) = delete;

    const std::vector<std::unique_ptr<Layer>>& layers() const { return layers_; }
    Layer* find(const std::string& key);
    const Layer* find(const std::string& key) const;

    // Every --layers name, in registry order ("control, extraordinary, surface, patches, ...").
    static std::string knownLayerNames();
    // Applies a comma-separated --layers list: the named layers on at their listed opacity
    // (before --opacity), all others off (aliases
    // such as "lfs" also set their layer's mode). Throws InputError for unknown names.
    void applyLayerList(const std::string& list);

    // Rebuilds the layers whose inputs in R changed; a new control mesh clears the pick.
    // COMPARISON (may be null): the run with the other evaluator, kept for the layers.
    void rebuild(const medialoop::PipelineResult& r,
                 std::shared_ptr<const medialoop::PipelineResult> comparison = nullptr);
    // The same, and R is kept as result().
    void rebuild(std::shared_ptr<const medialoop::PipelineResult> r,
                 std::shared_ptr<const medialoop::PipelineResult> comparison);
    // The comparison run of the last rebuild() if it is of the same control mesh and
    // display level as the shown one and differs only in what ComparisonSpec.h may change,
    // else null.
    const medialoop::PipelineResult* comparison() const { return comparison_.get(); }
    // The slice view whose section the slice-3d layer draws (null: none, B's half).
    const SliceView* slice() const { return slice_; }
    void setSlice(const SliceView* s) { slice_ = s; }
    // Side by side: each run has its own scene and its layers their own state. The user's
    // choices in OTHER's layers (visibility, colour, opacity, colourings, counts:
    // Layer::copyChoices) when the panel's edits apply to both runs; never what a run computed.
    void copyChoicesFrom(const Scene& other);
    // Every frame from A to B: the colour ranges only (Layer::shareRanges).
    void shareRangesFrom(const Scene& other);
    // The visible layers' legends (Layer::legends), in registry order.
    std::vector<Legend> legends() const;
    // B's scene of a side-by-side view (its lfs-diff is lfs(A) - lfs(B) like A's, not B - A).
    bool isRunB() const { return runB_; }
    void setRunB(bool b) { runB_ = b; }
    // Why comparison() is null, for the layers that show it ("comparison run B is off").
    std::string comparisonWhy;
    // The result of the last rebuild() (null before the first): which run this scene shows.
    const medialoop::PipelineResult* result() const { return result_.get(); }
    std::shared_ptr<const medialoop::PipelineResult> resultPtr() const { return result_; }
    // The comparison argument of the last rebuild() (before the check comparison() makes).
    const medialoop::PipelineResult* rebuiltWith() const { return builtWith_; }
    // Some layer plays by itself (Layer::playing); tick() advances every layer once a frame.
    bool playing() const;
    void tick();
    // Some visible layer shows the comparison run.
    bool wantsComparison() const;
    // Some visible layer shows the per-patch tessellation rates (PipelineParams::computeRates).
    bool wantsRates() const;
    // Some visible layer shows the eps-sampling (PipelineParams::computeSampling).
    bool wantsSampling() const;
    // The largest Layer::wantsMedialMesh of the visible layers (-1: none shows it).
    int wantsMedialMesh() const;
    // PARAMS asking for what the visible layers show of the medial mesh.
    void requestMedialMesh(medialoop::PipelineParams& params) const;
    double rebuildSeconds = 0;

    // Scene box: union of the layers' bounds (control mesh, display tessellation).
    glm::vec3 lo{-1.0f}, hi{1.0f};
    bool hasGeometry = false;
    float size() const { return glm::length(hi - lo); }  // for unbounded-sphere lines

    // The picked foot-point vertex of R.foot, -1 for none; pick() validates and tells the layers.
    // The pick is kept as a place on the surface (PickAnchor): when a rebuild brings another
    // foot tessellation, the picked vertex becomes the new one at (or nearest to) that place.
    int pickedVertex() const { return picked_; }
    const PickAnchor& pickedAnchor() const { return anchor_; }
    void pick(const medialoop::PipelineResult& r, int footVertex);
    // First hit of the ray with R's display tessellation; with KEEP (a clipping plane, kept
    // side dot(n, p) + w >= 0) the first hit on the kept side: the ray goes on through the
    // clipped-away parts, as the eye sees through the cut.
    std::optional<glm::vec3> raycast(const medialoop::PipelineResult& r, const glm::vec3& origin,
                                     const glm::vec3& dir,
                                     const std::optional<glm::vec4>& keep = std::nullopt) const;
    // Foot-point vertex of R nearest to P, -1 without foot points.
    int nearestFootVertex(const medialoop::PipelineResult& r, const glm::vec3& p) const;

    // All layers' OBJ files; the number written.
    int exportObj(const std::string& prefix, const medialoop::PipelineResult& r) const;

private:
    // Locator of T, built on first use and kept while T is the one asked for.
    const medialoop::TessellationLocator* locator(const std::shared_ptr<const medialoop::Tessellation>& t,
                                                  int slot) const;
    std::vector<std::unique_ptr<Layer>> layers_;
    int picked_ = -1;
    const SliceView* slice_ = nullptr;
    PickAnchor anchor_;
    std::shared_ptr<const medialoop::ValidatedMesh> lastMesh_;
    std::shared_ptr<const medialoop::Tessellation> lastFoot_;  // the foot tessellation anchor_ was last mapped to
    std::shared_ptr<const medialoop::PipelineResult> comparison_;
    std::shared_ptr<const medialoop::PipelineResult> result_;
    bool runB_ = false;
    const medialoop::PipelineResult* builtWith_ = nullptr;
    struct CachedLocator {
        std::shared_ptr<const medialoop::Tessellation> tessellation;
        std::unique_ptr<medialoop::TessellationLocator> locator;
    };
    mutable CachedLocator locators_[2];  // 0: display, 1: foot points
};

}  // namespace explorer
