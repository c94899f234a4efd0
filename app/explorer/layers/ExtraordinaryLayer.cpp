// "extraordinary": control vertices of valence != 6 as round markers coloured by valence.
#include "layers/Layer.h"

#include "Colormap.h"

namespace explorer {

using namespace medialoop;

namespace {

class ExtraordinaryLayer final : public Layer {
public:
    using Layer::Layer;

    void build(const PipelineResult& r, const Scene&) override {
        if (r.mesh == last_) return;
        last_ = r.mesh;
        points_.clear();
        available = false;
        if (!r.mesh) return;
        const TriMesh& m = r.mesh->mesh;
        const std::vector<int> valence = vertexValences(m);
        std::vector<Vertex> pts;
        for (std::size_t i = 0; i < m.points.size(); ++i)
            if (valence[i] != 6) {
                Vertex v;
                v.pos = toGlm(m.points[i]);
                v.color = glm::vec4(valenceColor(valence[i]), 1.0f);
                pts.push_back(v);
            }
        points_.upload(pts, GL_POINTS);
        available = !pts.empty();
    }

    void draw(DrawPass pass, DrawContext& ctx, const Scene&) const override {
        if (pass != DrawPass::Features) return;
        LineStyle s;
        s.colorMode = 1;
        s.pointSize = ctx.pointSize;
        s.roundPoints = true;
        s.depthBias = 2e-3f;
        ctx.lines(points_, color, opacity, s);
    }

private:
    std::shared_ptr<const ValidatedMesh> last_;
    GpuMesh points_;
};

}  // namespace

std::unique_ptr<Layer> makeExtraordinaryLayer(const LayerSpec& spec) {
    return std::make_unique<ExtraordinaryLayer>(spec);
}

}  // namespace explorer
