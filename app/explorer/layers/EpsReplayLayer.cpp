// "eps-replay": one patch's eps-recursion (seed ch. 3.3, 3.4) replayed step by step, for
// teaching: the sub-triangle tested at the current step on the limit surface (green when it is
// accepted, red when it is split, grey otherwise), its enclosing ball B(c, r) when the seed's
// test lfs(c) > 3 r / eps was made (translucent, in the layer's colour), and the leaves
// accepted so far (pale green by the tight criterion, teal by the seed's). The panel's
// "eps recursion" section has the patch (the pick's by default), a step slider, play/pause
// and the step's tests. The trace is core's (traceEpsRecursion: the sampling's own recursion
// of that patch, with the run's eps, criterion and lfs), computed on the UI thread on demand
// (the layer shown or its section open) for the one patch.
#include "layers/Layer.h"
#include "layers/Scene.h"
#include "PanelText.h"
#include "ReplayControls.h"

#include "medialoop/sampling/EpsRecursionTrace.h"

#include <imgui.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <chrono>

namespace explorer {

using namespace medialoop;

namespace {

constexpr double kStepSeconds = 0.5;  // one step per half second while playing
constexpr int kEdgeSegments = 12;     // and its outline as a polyline of this many segments a side

const glm::vec3 kSplitColor(0.9f, 0.15f, 0.12f);
const glm::vec3 kAcceptedColor(0.1f, 0.75f, 0.2f);
const glm::vec3 kTightLeafColor(0.62f, 0.9f, 0.6f);
const glm::vec3 kSeedLeafColor(0.45f, 0.8f, 0.85f);
const glm::vec3 kOtherColor(0.55f, 0.55f, 0.55f);  // unproven, depth cap, discarded

glm::vec3 outcomeColor(EpsOutcome o) {
    if (o == EpsOutcome::Split) return kSplitColor;
    return accepted(o) ? kAcceptedColor : kOtherColor;
}

glm::vec3 leafColor(EpsOutcome o) {
    if (o == EpsOutcome::CoveredTight) return kTightLeafColor;
    if (o == EpsOutcome::AcceptedSeed) return kSeedLeafColor;
    return kOtherColor;
}

class EpsReplayLayer final : public Layer {
public:
    using Layer::Layer;

    void build(const PipelineResult& r, const Scene&) override {
        available = r.surface && r.lfs;
        if (sphere_.empty()) sphere_.upload(unitSphereTriangles(3), GL_TRIANGLES);
        surface_ = r.surface;
        lfs_ = r.lfs;
        params_ = r.params;
        if (visible) ensureTrace();
    }

    void picked(const PipelineResult& r, const Scene& scene) override {
        const int v = scene.pickedVertex();
        pickPatch_ = v >= 0 && r.foot && v < int(r.foot->vertices.size()) ? r.foot->vertices[std::size_t(v)].patch : -1;
        if (visible) ensureTrace();
    }

    bool setReplay(int patch, int step) override {
        patch_ = patch;
        requestedStep_ = step;
        hasRequest_ = true;
        visible = true;
        ensureTrace();
        return true;
    }

    std::string replayError() const override {
        if (!hasRequest_) return {};
        if (!requestError_.empty()) return requestError_;
        if (!hasTrace_) {
            if (patch_ < 0 && pickPatch_ < 0) return "--eps-step needs --eps-patch P or a pick (--pick-vertex N)";
            return "--eps-patch needs a run with lfs (the medial axis)";
        }
        return {};
    }

    bool playing() const override { return clock_.playing && hasTrace_; }

    void tick() override {
        if (!playing()) return;
        if (!clock_.due(kStepSeconds)) return;
        if (step_ >= lastStep()) {
            clock_.playing = false;
            return;
        }
        setStep(step_ + 1);
    }

    void draw(DrawPass pass, DrawContext& ctx, const Scene&) const override {
        if (!hasTrace_) return;
        if (pass == DrawPass::Surfaces) {
            MeshStyle s;
            s.colorMode = 1;
            s.flat = true;
            ctx.mesh(leaves_, color, 1.0f, s);
            ctx.mesh(current_, color, 1.0f, s);
        } else if (pass == DrawPass::Wireframes) {
            LineStyle s;
            s.colorMode = 1;
            ctx.lines(leafEdges_, color, 0.8f, s);
        } else if (pass == DrawPass::Overlay) {
            LineStyle s;
            s.colorMode = 1;
            s.depthBias = 2e-3f;
            ctx.lines(outline_, color, 1.0f, s);
            const EpsRecursionStep& st = trace_.steps[std::size_t(step_)];
            if (st.seedTested && st.ball.radius > 0) {
                MeshStyle m;
                m.model = glm::scale(glm::translate(glm::mat4(1.0f), toGlm(st.ball.centre)), glm::vec3(float(st.ball.radius)));
                glEnable(GL_CULL_FACE);  // a transparent sphere: back faces, then front faces
                for (GLenum face : {GL_FRONT, GL_BACK}) {
                    glCullFace(face);
                    ctx.mesh(sphere_, color, opacity, m);
                }
                glDisable(GL_CULL_FACE);
                s.pointSize = ctx.pointSize;
                s.roundPoints = true;
                ctx.lines(centre_, color, 1.0f, s);
            }
        }
    }

    bool hasOpacitySlider() const override { return true; }

    void panelSection(PanelContext&) override {
        if (visible) ImGui::SetNextItemOpen(true, ImGuiCond_Once);  // open with its layer
        if (!ImGui::CollapsingHeader("eps recursion (replay of a patch)")) return;
        ensureTrace();
        int patch = patch_;
        ImGui::SetNextItemWidth(120);
        if (ImGui::InputInt("patch (-1: the pick's)##eps-replay", &patch)) {
            patch_ = std::max(-1, patch);
            ensureTrace();
        }
        if (!hasTrace_) {
            ImGui::TextDisabled(surface_ && lfs_ ? "pick a foot point or enter a patch" : "no lfs yet (run the pipeline)");
            return;
        }
        replayControls("eps-replay", step_, lastStep(), clock_, [this](int k) { setStep(k); });
        for (const std::string& line : stepText()) textWrapped(line);
    }

private:
    struct Key {
        const LimitSurface* surface = nullptr;
        const LfsOracle* lfs = nullptr;
        int patch = -1;
        double eps = 0, delta = 0;
        EpsCriterion criterion = EpsCriterion::Tight;
        int tolExp = 0;
        bool operator==(const Key& o) const {
            return surface == o.surface && lfs == o.lfs && patch == o.patch && eps == o.eps && delta == o.delta &&
                   criterion == o.criterion && tolExp == o.tolExp;
        }
    };

    int lastStep() const { return int(trace_.steps.size()) - 1; }

    // The trace of the patch asked for (or the pick's), computed when it changed.
    void ensureTrace() {
        const int patch = patch_ >= 0 ? patch_ : pickPatch_;
        if (!surface_ || !lfs_ || patch < 0) {
            clearTrace();
            return;
        }
        if (patch >= surface_->numPatches()) {
            if (hasRequest_)
                requestError_ = "--eps-patch " + std::to_string(patch) + " is not a patch (" +
                                std::to_string(surface_->numPatches()) + " patches)";
            clearTrace();
            return;
        }
        const Key key{surface_.get(), lfs_.get(), patch, params_.eps, params_.delta, params_.criterion, params_.tolExp};
        if (hasTrace_ && key == key_) return;
        key_ = key;
        trace_ = traceEpsRecursion(*surface_, *lfs_, epsSamplingOptions(params_, surface_->diameter()), patch);
        hasTrace_ = !trace_.steps.empty();
        clock_.playing = false;
        if (!hasTrace_) return;
        buildLeaves();
        int step = 0;
        requestError_.clear();
        if (hasRequest_) {
            if (requestedStep_ == -1) step = lastStep();
            else if (requestedStep_ >= 0 && requestedStep_ <= lastStep()) step = requestedStep_;
            else
                requestError_ = "--eps-step " + std::to_string(requestedStep_) + " is not a step of patch " +
                                std::to_string(patch) + "'s recursion (0.." + std::to_string(lastStep()) +
                                ", -1 for the last)";
        }
        setStep(step);
    }

    void clearTrace() {
        hasTrace_ = false;
        clock_.playing = false;
        key_ = Key{};
        leaves_.clear();
        leafEdges_.clear();
        current_.clear();
        outline_.clear();
        centre_.clear();
    }

    // Sub-triangle (a, b, c) of the patch's domain on the limit surface: filled (flat shaded)
    // and its outline, evaluated by the surface (no geometry of its own).
    void fill(const EpsRecursionStep& s, const glm::vec3& c, std::vector<Vertex>& out) const {
        // n^2 flat triangles, finer for the large ones near the root, so that their chords stay
        // in front of the limit surface's own (pushed back) triangles instead of dipping below.
        const int n = std::max(2, 32 >> std::min(s.depth, 4));
        auto at = [&](int i, int j) {
            const Vec2 uv = s.a + (double(i) / n) * (s.b - s.a) + (double(j) / n) * (s.c - s.a);
            Vertex x;
            x.pos = toGlm(surface_->position(trace_.patch, uv.x(), uv.y()));
            x.color = glm::vec4(c, 1.0f);
            return x;
        };
        for (int i = 0; i < n; ++i)
            for (int j = 0; i + j < n; ++j) {
                out.push_back(at(i, j));
                out.push_back(at(i + 1, j));
                out.push_back(at(i, j + 1));
                if (i + j + 1 < n) {
                    out.push_back(at(i + 1, j));
                    out.push_back(at(i + 1, j + 1));
                    out.push_back(at(i, j + 1));
                }
            }
    }

    void outline(const EpsRecursionStep& s, const glm::vec3& c, std::vector<Vertex>& out) const {
        const Vec2 corner[3] = {s.a, s.b, s.c};
        for (int e = 0; e < 3; ++e)
            for (int k = 0; k < kEdgeSegments; ++k)
                for (int end = 0; end < 2; ++end) {
                    const double t = double(k + end) / kEdgeSegments;
                    const Vec2 uv = (1 - t) * corner[e] + t * corner[(e + 1) % 3];
                    Vertex x;
                    x.pos = toGlm(surface_->position(trace_.patch, uv.x(), uv.y()));
                    x.color = glm::vec4(c, 1.0f);
                    out.push_back(x);
                }
    }

    // Every leaf's fill and edges once, in step order; a step shows the prefix before it.
    void buildLeaves() {
        leafFill_.clear();
        leafWire_.clear();
        fillEnd_.assign(trace_.steps.size() + 1, 0);
        wireEnd_.assign(trace_.steps.size() + 1, 0);
        for (std::size_t k = 0; k < trace_.steps.size(); ++k) {
            const EpsRecursionStep& s = trace_.steps[k];
            if (s.outcome != EpsOutcome::Split) {
                fill(s, leafColor(s.outcome), leafFill_);
                outline(s, glm::vec3(0.15f), leafWire_);
            }
            fillEnd_[k + 1] = leafFill_.size();
            wireEnd_[k + 1] = leafWire_.size();
        }
    }

    void setStep(int k) {
        step_ = std::clamp(k, 0, lastStep());
        const EpsRecursionStep& s = trace_.steps[std::size_t(step_)];
        // The leaves before this step (this one is drawn as the current one).
        leaves_.upload(std::vector<Vertex>(leafFill_.begin(), leafFill_.begin() + long(fillEnd_[std::size_t(step_)])),
                       GL_TRIANGLES);
        leafEdges_.upload(std::vector<Vertex>(leafWire_.begin(), leafWire_.begin() + long(wireEnd_[std::size_t(step_)])),
                          GL_LINES);
        std::vector<Vertex> cur, line, centre;
        fill(s, glm::mix(outcomeColor(s.outcome), glm::vec3(1.0f), 0.35f), cur);
        outline(s, outcomeColor(s.outcome), line);
        if (s.seedTested) {
            Vertex x;
            x.pos = toGlm(s.ball.centre);
            x.color = glm::vec4(color, 1.0f);
            centre.push_back(x);
        }
        current_.upload(cur, GL_TRIANGLES);
        outline_.upload(line, GL_LINES);
        centre_.upload(centre, GL_POINTS);
    }

    std::vector<std::string> stepText() const {
        std::vector<std::string> out;
        const double D = surface_->diameter();
        long acceptedCount = 0, splits = 0;
        for (const EpsRecursionStep& s : trace_.steps) acceptedCount += accepted(s.outcome), splits += s.outcome == EpsOutcome::Split;
        out.push_back(format("patch %d, eps = %.3g, %s criterion: %d sub-triangles, %ld accepted, %ld split", trace_.patch,
                             trace_.eps, toString(trace_.criterion), lastStep() + 1, acceptedCount, splits));
        const EpsRecursionStep& s = trace_.steps[std::size_t(step_)];
        out.push_back(format("step %d, depth %d: (u, v) (%.4g, %.4g) (%.4g, %.4g) (%.4g, %.4g)", step_, s.depth, s.a.x(),
                             s.a.y(), s.b.x(), s.b.y(), s.c.x(), s.c.y()));
        if (s.tightTested) {
            if (s.tight.upper < 0)
                out.push_back(format("tight: sup (d(p, corners) - eps lfs(p)) <= %.3g D < 0: covered", s.tight.upper / D));
            else if (s.tight.lower >= 0)
                out.push_back(format("tight: a sample has d - eps lfs = %.3g D >= 0: not covered", s.tight.lower / D));
            else
                out.push_back(format("tight: max sampled %.3g D < 0, but the bound does not certify it", s.tight.lower / D));
        }
        if (s.seedTested)
            out.push_back(format("seed: B(c, r = %.4g D), lfs(c) = %.4g D %s 3r/eps = %.4g D", s.ball.radius / D,
                                 s.lfsCentre / D, s.lfsCentre > s.seedBound ? ">" : "<=", s.seedBound / D));
        out.push_back(std::string("-> ") + toString(s.outcome));
        return out;
    }

    std::shared_ptr<const LimitSurface> surface_;
    std::shared_ptr<const LfsOracle> lfs_;
    PipelineParams params_;
    int patch_ = -1;      // asked for; -1: the pick's
    int pickPatch_ = -1;  // the picked foot point's patch
    Key key_;
    EpsRecursionTrace trace_;
    bool hasTrace_ = false;
    int step_ = 0;
    ReplayClock clock_;
    bool hasRequest_ = false;  // --eps-patch / --eps-step
    int requestedStep_ = 0;
    std::string requestError_;
    std::vector<Vertex> leafFill_, leafWire_;
    std::vector<std::size_t> fillEnd_, wireEnd_;
    GpuMesh sphere_, leaves_, leafEdges_, current_, outline_, centre_;
};

}  // namespace

std::unique_ptr<Layer> makeEpsReplayLayer(const LayerSpec& spec) { return std::make_unique<EpsReplayLayer>(spec); }

}  // namespace explorer
