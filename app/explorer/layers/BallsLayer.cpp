// "balls": the medial axis transform's defining property shown with a few balls. The union
// of all inner maximal balls is the solid; N of the inner medial spheres (converged ones),
// chosen by core's coveringBallOrder (medial/BallSelection.h: largest first, skipping balls
// whose centre lies in one already taken), drawn as opaque shaded spheres, so that their
// union visibly fills out the shape as N grows. N is the panel's count slider (log scale,
// 1..2000) or --balls N. Drawn as sphere impostors (GpuSpheres, shaders/ball.*: one instanced
// quad per ball, ray-cast per fragment, nearest first), one draw call for 2000 balls: the
// merged icosphere mesh they replace (480k vertices for 2000 balls) took 175 ms a frame under
// llvmpipe (docs/PERFORMANCE.md).
#include "layers/Layer.h"
#include "PanelText.h"

#include "medialoop/medial/BallSelection.h"

#include <imgui.h>

#include <algorithm>

namespace explorer {

using namespace medialoop;

namespace {

constexpr int kMaxBalls = 2000;

class BallsLayer final : public Layer {
public:
    using Layer::Layer;

    // Before a GL context exists (the command line): the mesh is built by the next build().
    // With a context and spheres the mesh is rebuilt at once, else by the next build().
    bool setCount(int n) override {
        n = std::clamp(n, 1, kMaxBalls);
        if (n == count_ && !dirty_) return true;
        count_ = n;
        dirty_ = true;
        if (spheres_ && glAlive()) rebuildMesh();
        return true;
    }

    int count() const override { return count_; }
    void copyChoices(const Layer& other) override {
        const int n = other.count();
        if (n > 0) setCount(n);
    }

    void build(const PipelineResult& r, const Scene&) override {
        available = r.spheres != nullptr;
        if (r.spheres != spheres_) {
            spheres_ = r.spheres;
            // Every prefix of the order is the greedy choice for that count, so the slider
            // only takes a prefix; the order is computed once per sphere set.
            order_ = spheres_ ? coveringBallOrder(spheres_->inner, kMaxBalls) : std::vector<int>{};
            dirty_ = true;
        }
        if (dirty_) rebuildMesh();
    }

    // No bounds: the union of balls reconstructs the shape, which the surface frames, and a
    // baseline's stray ball (a sliver's pole) must not push the camera away from it.

    void draw(DrawPass pass, DrawContext& ctx, const Scene&) const override {
        if (pass != DrawPass::Surfaces) return;
        if (mesh_.empty()) return;
        ctx.spheres(mesh_, opacity);
    }

    bool hasOpacitySlider() const override { return true; }

    void panelRow(PanelContext&) override {
        ImGui::PushID(this);
        int n = count_;
        // Logarithmic: 1, 10, 100 and 1000 balls each get a readable stretch of the slider.
        if (ImGui::SliderInt("balls", &n, 1, kMaxBalls, "%d", ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp) && n != count_) {
            setCount(n);
        }
        if (spheres_)
            textWrapped(format("%d of %d ordered inner balls (converged; largest first, centres outside the "
                               "balls before)", std::min(count_, int(order_.size())), int(order_.size())));
        ImGui::PopID();
    }

    void panelStatistics(PanelContext&) override {
        if (spheres_) textWrapped(format("medial balls shown: %d", std::min(count_, int(order_.size()))));
    }

private:
    void rebuildMesh() {
        dirty_ = false;
        const int n = std::min(count_, int(order_.size()));
        if (!spheres_ || n <= 0) {
            mesh_.clear();
            return;
        }
        std::vector<GpuSphere> v;
        v.reserve(std::size_t(n));
        for (int k = 0; k < n; ++k) {
            const MedialSphere& s = spheres_->inner[std::size_t(order_[std::size_t(k)])];
            const glm::vec3 c = toGlm(s.centre);
            const float r = float(s.radius);
            // One hue, a lightness per ball (a fixed hash of its rank), so that neighbouring
            // balls of the union stay apart.
            const float shade = 0.78f + 0.3f * float((k * 2654435761u) % 1000u) / 1000.0f;
            const glm::vec4 col(glm::min(color * shade, glm::vec3(1.0f)), 1.0f);
            v.push_back({c, r, col});
        }
        mesh_.upload(std::move(v));
    }

    std::shared_ptr<const MedialSpheres> spheres_;
    std::vector<int> order_;  // coveringBallOrder of the inner spheres
    int count_ = 24;
    bool dirty_ = true;
    GpuSpheres mesh_;
};

}  // namespace

std::unique_ptr<Layer> makeBallsLayer(const LayerSpec& spec) { return std::make_unique<BallsLayer>(spec); }

}  // namespace explorer
