// "gregory": the footprint of Bfr's Gregory end caps at the shown run's approx level
// (core surface/GregoryFootprint.h) outlined on the limit surface: around every
// extraordinary vertex the ring where Bfr stops evaluating the exact Loop surface. With the
// exact evaluator it shows where a Bfr run at that level would cap.
#include "layers/Layer.h"
#include "PanelText.h"

#include "medialoop/surface/GregoryFootprint.h"

#include <imgui.h>

namespace explorer {

using namespace medialoop;

namespace {

class GregoryLayer final : public Layer {
public:
    using Layer::Layer;

    void build(const PipelineResult& r, const Scene&) override {
        const int level = r.params.approxLevelSmooth;
        if (r.surface == surface_ && level == level_) return;
        surface_ = r.surface;
        level_ = level;
        lines_.clear();
        caps_ = 0;
        available = false;
        if (!surface_) return;
        // Lines on the surface, not chords, so that they follow its curvature near the EV.
        const auto outline = gregoryFootprintOutline(*surface_, level_, kSamplesPerEdge);
        std::vector<Vertex> v;
        for (const auto& line : outline)
            for (std::size_t i = 0; i + 1 < line.size(); ++i) {
                Vertex a, b;
                a.pos = toGlm(line[i]);
                b.pos = toGlm(line[i + 1]);
                v.push_back(a);
                v.push_back(b);
            }
        lines_.upload(v, GL_LINES);
        caps_ = int(outline.size());
        available = caps_ > 0;
    }

    void draw(DrawPass pass, DrawContext& ctx, const Scene&) const override {
        if (pass != DrawPass::Features) return;
        LineStyle s;
        s.depthBias = 3e-3f;  // over the surface and the wireframes, like the other line layers
        ctx.lines(lines_, color, opacity, s);
    }

    void panelStatistics(PanelContext&) override {
        textWrapped(format("Gregory caps: %d corner sub-triangles of size 2^-%d", caps_, level_));
    }

private:
    static constexpr int kSamplesPerEdge = 12;
    std::shared_ptr<const LimitSurface> surface_;
    int level_ = -1;
    int caps_ = 0;
    GpuMesh lines_;
};

}  // namespace

std::unique_ptr<Layer> makeGregoryLayer(const LayerSpec& spec) { return std::make_unique<GregoryLayer>(spec); }

}  // namespace explorer
