// "tess-wire": the edges of the display tessellation (PipelineResult::display).
#include "layers/Layer.h"

namespace explorer {

using namespace medialoop;

namespace {

class TessWireLayer final : public Layer {
public:
    using Layer::Layer;

    void build(const PipelineResult& r, const Scene&) override {
        if (r.display == last_) return;
        last_ = r.display;
        wire_.clear();
        available = false;
        if (!r.display) return;
        const Tessellation& t = *r.display;
        std::vector<Vertex> wire;
        wire.reserve(t.triangles.size() * 6);
        for (const Tri& tri : t.triangles)
            for (int c = 0; c < 3; ++c) {
                Vertex a, b;
                a.pos = toGlm(t.vertices[std::size_t(tri[std::size_t(c)])].geom.p);
                b.pos = toGlm(t.vertices[std::size_t(tri[std::size_t((c + 1) % 3)])].geom.p);
                wire.push_back(a);
                wire.push_back(b);
            }
        wire_.upload(wire, GL_LINES);
        available = true;
    }

    void draw(DrawPass pass, DrawContext& ctx, const Scene&) const override {
        if (pass == DrawPass::Wireframes) ctx.lines(wire_, color, opacity, LineStyle{});
    }

private:
    std::shared_ptr<const Tessellation> last_;
    GpuMesh wire_;
};

}  // namespace

std::unique_ptr<Layer> makeTessWireLayer(const LayerSpec& spec) { return std::make_unique<TessWireLayer>(spec); }

}  // namespace explorer
