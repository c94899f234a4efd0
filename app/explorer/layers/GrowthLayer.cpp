// "growth": the radius search of the picked foot point's inner or outer medial sphere, replayed
// step by step (seed ch. 3.2), for teaching: the ball tested at the current step (translucent,
// in the layer's colour), the surface point that showed it was not empty (orange; the earlier
// ones grey), the foot point (yellow) and the normal line; at the last step the sphere found
// and its two touch points. The panel's "Sphere growth" section has the side, a step slider,
// play/pause and the step's readout. The trace is core's (growMedialSphere with a
// SphereGrowthTrace), computed on the UI thread for the one picked sphere only: one search,
// milliseconds. It is a fresh search from the first bound, not the run's, which started from
// a neighbour's touch point (MedialSpheres.h): both end within tau of the medial radius.
#include "layers/Layer.h"
#include "layers/Scene.h"
#include "PanelText.h"
#include "ReplayControls.h"

#include "medialoop/medial/SphereGrowthTrace.h"
#include "medialoop/surface/PatchBvh.h"

#include <imgui.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <chrono>

namespace explorer {

using namespace medialoop;

namespace {

constexpr double kStepSeconds = 0.5;  // one step per half second while playing

const glm::vec3 kFootColor(1.0f, 1.0f, 0.2f);       // as the spheres layer's foot point
const glm::vec3 kForcingColor(1.0f, 0.45f, 0.0f);   // the point that rejects the current ball
const glm::vec3 kEarlierColor(0.45f, 0.45f, 0.45f);  // forcing points of earlier steps
const glm::vec3 kNormalColor(0.35f, 0.35f, 0.35f);

class GrowthLayer final : public Layer {
public:
    using Layer::Layer;

    void build(const PipelineResult& r, const Scene&) override {
        available = r.surface && r.bvh && r.foot;
        if (sphere_.empty()) sphere_.upload(unitSphereTriangles(3), GL_TRIANGLES);
    }

    void picked(const PipelineResult& r, const Scene& scene) override {
        const int v = scene.pickedVertex();
        const bool valid = v >= 0 && r.surface && r.bvh && r.foot && v < int(r.foot->vertices.size());
        // Every snapshot calls this: recompute only when the sphere to replay changed.
        if (!valid) {
            clearTrace();
            return;
        }
        const SurfaceSample& s = r.foot->vertices[std::size_t(v)];
        const Key key{r.surface.get(), r.bvh.get(), s.patch, s.u, s.v, side_, r.params.tolExp, r.params.startLevel,
                      r.params.search};
        vertex_ = v;
        method_ = r.params.method;
        hasRunSpheres_ = r.spheres && std::size_t(v) < r.spheres->inner.size() && std::size_t(v) < r.spheres->outer.size();
        if (hasRunSpheres_) runInner_ = r.spheres->inner[std::size_t(v)], runOuter_ = r.spheres->outer[std::size_t(v)];
        sceneSize_ = scene.size();
        if (hasTrace_ && key == key_) return;
        key_ = key;
        surface_ = r.surface;
        bvh_ = r.bvh;
        foot_ = s;
        options_ = medialSphereOptions(r.params);
        recompute();
    }

    bool setReplay(int side, int step) override {
        side_ = side < 0 ? -1 : 1;
        requestedStep_ = step;
        hasRequest_ = true;
        visible = true;
        return true;
    }

    std::string replayError() const override {
        if (!hasRequest_) return {};
        if (!hasTrace_) return "--growth-step needs a picked foot point (--pick-vertex N) on a run with medial spheres";
        return requestError_;
    }

    bool playing() const override { return clock_.playing && hasTrace_; }

    void tick() override {
        if (!playing()) return;
        if (!clock_.due(kStepSeconds)) return;
        if (step_ >= lastStep()) {
            clock_.playing = false;  // stays on the sphere found
            return;
        }
        setStep(step_ + 1);
    }

    void draw(DrawPass pass, DrawContext& ctx, const Scene&) const override {
        if (pass != DrawPass::Overlay || !hasTrace_) return;
        const Ball b = ballAt(step_);
        if (b.radius > 0 && b.radius < kUnboundedRadiusFactor * 0.5 * trace_.diameter) {
            MeshStyle s;
            s.model = glm::scale(glm::translate(glm::mat4(1.0f), toGlm(b.centre)), glm::vec3(float(b.radius)));
            glEnable(GL_CULL_FACE);  // a transparent sphere: back faces, then front faces
            for (GLenum face : {GL_FRONT, GL_BACK}) {
                glCullFace(face);
                ctx.mesh(sphere_, color, opacity, s);
            }
            glDisable(GL_CULL_FACE);
        }
        LineStyle s;
        s.colorMode = 1;
        ctx.lines(lines_, color, 1.0f, s);
        s.roundPoints = true;
        s.depthBias = 2e-3f;
        s.pointSize = 0.7f * ctx.pointSize;
        ctx.lines(earlier_, color, 1.0f, s);
        s.pointSize = 1.3f * ctx.pointSize;
        ctx.lines(points_, color, 1.0f, s);
    }

    bool hasOpacitySlider() const override { return true; }

    void panelSection(PanelContext&) override {
        if (visible) ImGui::SetNextItemOpen(true, ImGuiCond_Once);  // open with its layer
        if (!ImGui::CollapsingHeader("Sphere growth (replay of the pick)")) return;
        if (vertex_ < 0) {
            ImGui::TextDisabled("no foot point picked (click the surface), or the run has no patch BVH yet");
            return;
        }
        int side = side_ < 0 ? 0 : 1;
        ImGui::TextUnformatted("side");
        ImGui::SameLine();
        bool sideChanged = ImGui::RadioButton("inner##growth", &side, 0);
        ImGui::SameLine();
        sideChanged |= ImGui::RadioButton("outer##growth", &side, 1);
        if (sideChanged && (side == 0 ? -1 : 1) != side_) {
            side_ = side == 0 ? -1 : 1;
            if (surface_) {
                key_.side = side_;
                recompute();
            }
        }
        if (!hasTrace_) {
            ImGui::TextDisabled("no trace (the run has no surface search yet)");
            return;
        }
        replayControls("growth", step_, lastStep(), clock_, [this](int k) { setStep(k); });
        for (const std::string& line : stepText()) textWrapped(line);
        if (method_ != MedialMethod::Smooth)
            ImGui::TextDisabled("(the smooth method's search; the run's MA is %s)", toString(method_));
    }

private:
    struct Key {
        const LimitSurface* surface = nullptr;
        const PatchBvh* bvh = nullptr;
        int patch = -1;
        double u = 0, v = 0;
        int side = -1, tolExp = 0, startLevel = 0;
        RadiusSearch search = RadiusSearch::ShrinkingBall;
        bool operator==(const Key& o) const {
            return surface == o.surface && bvh == o.bvh && patch == o.patch && u == o.u && v == o.v && side == o.side &&
                   tolExp == o.tolExp && startLevel == o.startLevel && search == o.search;
        }
    };
    struct Ball {
        Vec3 centre = Vec3::Zero();
        double radius = 0;
    };

    // Steps 0 .. steps-1 are the tested balls; the one after the last is the sphere found.
    int lastStep() const { return int(trace_.steps.size()); }
    bool atResult(int k) const { return k >= lastStep(); }

    Ball ballAt(int k) const {
        if (atResult(k)) return {trace_.result.centre, trace_.result.radius};
        const SphereGrowthStep& s = trace_.steps[std::size_t(k)];
        return {s.centre, s.radius};
    }

    void clearTrace() {
        hasTrace_ = false;
        clock_.playing = false;
        vertex_ = -1;
        surface_.reset();
        bvh_.reset();
        points_.clear();
        earlier_.clear();
        lines_.clear();
    }

    // The trace is core's: the same search growMedialSphere runs, from the first bound.
    void recompute() {
        key_.side = side_;
        trace_ = SphereGrowthTrace{};
        growMedialSphere(*surface_, *bvh_, foot_, side_, options_, nullptr, &trace_);
        hasTrace_ = true;
        clock_.playing = false;
        requestError_.clear();
        int step = 0;
        if (hasRequest_) {
            const int last = lastStep();
            if (requestedStep_ == -1) step = last;
            else if (requestedStep_ >= 0 && requestedStep_ <= last) step = requestedStep_;
            else
                requestError_ = "--growth-step " + std::to_string(requestedStep_) + " is not a step of the " +
                                (side_ < 0 ? "inner" : "outer") + " sphere's search at foot vertex " +
                                std::to_string(vertex_) + " (0.." + std::to_string(last) + ", -1 for the last)";
        }
        setStep(step);
    }

    void setStep(int k) {
        step_ = std::clamp(k, 0, lastStep());
        std::vector<Vertex> pts, earlier, lines;
        auto point = [](std::vector<Vertex>& out, const Vec3& p, const glm::vec3& c) {
            Vertex x;
            x.pos = toGlm(p);
            x.color = glm::vec4(c, 1.0f);
            out.push_back(x);
        };
        auto line = [&](const Vec3& a, const Vec3& b, const glm::vec3& c) {
            point(lines, a, c);
            point(lines, b, c);
        };
        const Vec3& p = trace_.foot;
        // The normal line up to the first ball's centre (or a quarter scene for a sentinel),
        // the current radius along it in the layer's colour.
        const double first = std::min(trace_.initialRadius, 0.25 * double(sceneSize_));
        line(p, p + first * trace_.direction, kNormalColor);
        const Ball b = ballAt(step_);
        const bool bounded = b.radius < kUnboundedRadiusFactor * 0.5 * trace_.diameter;
        if (bounded) {
            line(p, b.centre, color);
            point(pts, b.centre, color);
        }
        for (int j = 0; j < std::min(step_, lastStep()); ++j)
            if (trace_.steps[std::size_t(j)].hit) point(earlier, trace_.steps[std::size_t(j)].point, kEarlierColor);
        if (!atResult(step_)) {
            const SphereGrowthStep& s = trace_.steps[std::size_t(step_)];
            if (s.hit) {
                line(s.centre, s.point, kForcingColor);
                point(pts, s.point, kForcingColor);
            }
        } else if (trace_.result.touchPatch >= 0 && bounded) {
            // The sphere found and its two touch points: the foot point and the second one.
            line(trace_.result.centre, trace_.result.touch, kForcingColor);
            point(pts, trace_.result.touch, kForcingColor);
        }
        point(pts, p, kFootColor);
        points_.upload(pts, GL_POINTS);
        earlier_.upload(earlier, GL_POINTS);
        lines_.upload(lines, GL_LINES);
    }

    std::vector<std::string> stepText() const {
        std::vector<std::string> out;
        const double D = trace_.diameter;
        const char* search = trace_.search == RadiusSearch::Bisection ? "bisection" : "shrinking ball";
        out.push_back(format("%s sphere of foot vertex %d, %s: %d steps; start r0 = %.5g D (%s)",
                             trace_.side < 0 ? "inner" : "outer", vertex_, search, lastStep(), trace_.initialRadius / D,
                             toString(trace_.start)));
        if (!atResult(step_)) {
            const SphereGrowthStep& s = trace_.steps[std::size_t(step_)];
            out.push_back(format("step %d: ball r = %.6g D, centre (%.4g, %.4g, %.4g)", step_, s.radius / D,
                                 s.centre.x(), s.centre.y(), s.centre.z()));
            if (s.hit) {
                const double depth = s.radius - (s.point - s.centre).norm();
                out.push_back(format("not empty: surface point on patch %d at (u, v) = (%.4g, %.4g), %.3g D inside",
                                     s.patch, s.u, s.v, depth / D));
                out.push_back(format("   point (%.4g, %.4g, %.4g) forces the shrink", s.point.x(), s.point.y(),
                                     s.point.z()));
            } else {
                out.push_back(format("empty: no surface point within r - tau (tau = %.2g D)", trace_.tau / D));
            }
            if (trace_.search == RadiusSearch::Bisection)
                out.push_back(format("   bracket [%.6g, %.6g] D", s.lower / D, s.upper / D));
            return out;
        }
        const MedialSphere& m = trace_.result;
        if (m.status == SphereStatus::Unbounded) {
            out.push_back("result: unbounded (no surface point ever inside: a half-space)");
            return out;
        }
        out.push_back(format("result: r = %.6g D, %s", m.radius / D, toString(m.status)));
        out.push_back(format("touch 1: the foot point (%.4g, %.4g, %.4g)", trace_.foot.x(), trace_.foot.y(),
                             trace_.foot.z()));
        if (m.touchPatch >= 0)
            out.push_back(format("touch 2: (%.4g, %.4g, %.4g) on patch %d at (u, v) = (%.4g, %.4g)", m.touch.x(),
                                 m.touch.y(), m.touch.z(), m.touchPatch, m.touchU, m.touchV));
        const MedialSphere& run = trace_.side < 0 ? runInner_ : runOuter_;
        if (hasRunSpheres_ && run.status != SphereStatus::Unbounded && method_ == MedialMethod::Smooth)
            out.push_back(format("the run's sphere: r = %.6g D in %d steps (it started from a neighbour's touch point)",
                                 run.radius / D, run.iterations));
        return out;
    }

    // What to replay.
    int side_ = -1;
    int vertex_ = -1;
    Key key_;
    std::shared_ptr<const LimitSurface> surface_;
    std::shared_ptr<const PatchBvh> bvh_;
    SurfaceSample foot_;
    MedialSphereOptions options_;
    MedialMethod method_ = MedialMethod::Smooth;
    MedialSphere runInner_, runOuter_;  // the run's spheres at the pick
    bool hasRunSpheres_ = false;
    float sceneSize_ = 1.0f;
    // The replay.
    SphereGrowthTrace trace_;
    bool hasTrace_ = false;
    int step_ = 0;
    ReplayClock clock_;
    // The command line's request (--growth-side, --growth-step).
    bool hasRequest_ = false;
    int requestedStep_ = 0;
    std::string requestError_;
    GpuMesh sphere_, points_, earlier_, lines_;
};

}  // namespace

std::unique_ptr<Layer> makeGrowthLayer(const LayerSpec& spec) { return std::make_unique<GrowthLayer>(spec); }

}  // namespace explorer
