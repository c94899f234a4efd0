// "slice-3d": the slice view's section (SliceView::lines3d: the cross-section curves of the
// limit surface and of both MA soups, the medial discs near the plane and the picked foot
// point's two discs) drawn as lines in the 3D view, in the clipping plane's place, so that the
// 2D figure and the shape it cuts are seen together. The sections are core's
// (base/PlaneSection.h, medial/SliceDiscs.h), computed by the slice view, which the explorer
// updates while this layer is shown (Explorer::renderScene), with or without its 2D window.
#include "PanelText.h"
#include "SliceView.h"
#include "layers/Layer.h"
#include "layers/Scene.h"

namespace explorer {

using namespace medialoop;

namespace {

class SliceLayer final : public Layer {
public:
    using Layer::Layer;

    void build(const PipelineResult& r, const Scene&) override { available = r.display != nullptr; }

    void draw(DrawPass pass, DrawContext& ctx, const Scene& scene) const override {
        if (pass != DrawPass::Features || !scene.slice()) return;
        const SliceView& s = *scene.slice();
        if (s.generation() != uploaded_) {
            lines_.upload(s.lines3d(), GL_LINES);
            uploaded_ = s.generation();
        }
        LineStyle style;
        style.colorMode = 1;      // the vertex colours: surface, inner, outer
        style.depthBias = 3e-3f;  // the curves lie on the surface and the MA sheets they cut
        ctx.lines(lines_, color, opacity, style);
    }

    void panelRow(PanelContext&) override {
        // Also while unticked: the rows below keep their place under the mouse.
        textWrapped("the clipping plane's section, discs as set in the slice view");
    }

private:
    mutable GpuMesh lines_;  // uploaded on the first draw after the slice view recomputed
    mutable std::uint64_t uploaded_ = ~0ull;
};

}  // namespace

std::unique_ptr<Layer> makeSliceLayer(const LayerSpec& spec) { return std::make_unique<SliceLayer>(spec); }

}  // namespace explorer
