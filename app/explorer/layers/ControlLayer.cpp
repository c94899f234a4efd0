// "control": the control mesh's edges; its box is part of the scene box.
#include "layers/Layer.h"

#include <limits>

namespace explorer {

using namespace medialoop;

namespace {

class ControlLayer final : public Layer {
public:
    using Layer::Layer;

    void build(const PipelineResult& r, const Scene&) override {
        if (r.mesh == last_) return;
        last_ = r.mesh;
        lines_.clear();
        available = hasBox_ = false;
        if (!r.mesh) return;
        const TriMesh& m = r.mesh->mesh;
        std::vector<Vertex> lines;
        lines.reserve(m.faces.size() * 6);
        lo_ = glm::vec3(std::numeric_limits<float>::max());
        hi_ = glm::vec3(-std::numeric_limits<float>::max());
        for (const auto& p : m.points) {
            lo_ = glm::min(lo_, toGlm(p));
            hi_ = glm::max(hi_, toGlm(p));
        }
        for (const Tri& f : m.faces)
            for (int i = 0; i < 3; ++i) {
                const int a = f[std::size_t(i)], b = f[std::size_t((i + 1) % 3)];
                if (a < b) {  // each edge of a closed manifold appears once as (a, b), a < b
                    Vertex va, vb;
                    va.pos = toGlm(m.points[std::size_t(a)]);
                    vb.pos = toGlm(m.points[std::size_t(b)]);
                    lines.push_back(va);
                    lines.push_back(vb);
                }
            }
        lines_.upload(lines, GL_LINES);
        available = hasBox_ = true;
    }

    bool bounds(glm::vec3& lo, glm::vec3& hi) const override {
        if (!hasBox_) return false;
        lo = lo_;
        hi = hi_;
        return true;
    }

    void draw(DrawPass pass, DrawContext& ctx, const Scene&) const override {
        if (pass == DrawPass::Features) ctx.lines(lines_, color, opacity, LineStyle{});
    }

private:
    std::shared_ptr<const ValidatedMesh> last_;
    GpuMesh lines_;
    bool hasBox_ = false;
    glm::vec3 lo_{0.0f}, hi_{0.0f};
};

}  // namespace

std::unique_ptr<Layer> makeControlLayer(const LayerSpec& spec) { return std::make_unique<ControlLayer>(spec); }

}  // namespace explorer
