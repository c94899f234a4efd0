// "eps": the eps-sampled mesh, flat triangles coloured by the recursion depth of their
// deepest corner (depth 0 = control vertex; viridis steps over 0..max depth), with its
// edges, and a depth legend under its row in the panel.
#include "layers/Layer.h"
#include "PanelText.h"

#include "Colormap.h"

#include "medialoop/sampling/EpsSampling.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace explorer {

using namespace medialoop;

namespace {

class EpsLayer final : public Layer {
public:
    using Layer::Layer;

    void build(const PipelineResult& r, const Scene&) override {
        if (r.eps == eps_) return;
        eps_ = r.eps;
        mesh_.clear();
        wire_.clear();
        samples_ = triangles_ = maxDepth_ = 0;
        available = false;
        if (!eps_) return;
        const EpsSampling& e = *eps_;
        std::vector<Vertex> v, wire;
        v.reserve(e.triangles.size() * 3);
        wire.reserve(e.triangles.size() * 6);
        for (const auto& s : e.samples) maxDepth_ = std::max(maxDepth_, s.depth);
        for (const Tri& t : e.triangles) {
            int d = 0;
            for (std::size_t c = 0; c < 3; ++c) d = std::max(d, e.samples[std::size_t(t[c])].depth);
            const glm::vec4 col(depthColor(d, maxDepth_), 1.0f);
            for (std::size_t c = 0; c < 3; ++c) {
                Vertex x;
                x.pos = toGlm(e.samples[std::size_t(t[c])].p);
                x.color = col;
                x.scalar = float(d);
                v.push_back(x);
                Vertex a, b;
                a.pos = x.pos;
                b.pos = toGlm(e.samples[std::size_t(t[(c + 1) % 3])].p);
                wire.push_back(a);
                wire.push_back(b);
            }
        }
        mesh_.upload(v, GL_TRIANGLES);
        wire_.upload(wire, GL_LINES);
        samples_ = int(e.samples.size());
        triangles_ = int(e.triangles.size());
        available = triangles_ > 0;
    }

    void draw(DrawPass pass, DrawContext& ctx, const Scene&) const override {
        if (pass == DrawPass::Surfaces) {
            MeshStyle s;
            s.colorMode = 1;
            s.flat = true;
            ctx.mesh(mesh_, color, opacity, s);
        } else if (pass == DrawPass::Wireframes) {
            ctx.lines(wire_, glm::vec3(0.1f), 0.5f, LineStyle{});
        }
    }

    // One swatch per recursion depth, in the layer's colours, labelled with the depth.
    void panelRow(PanelContext&) override {
        if (!visible || samples_ <= 0 || maxDepth_ < 0) return;
        ImDrawList* dl = ImGui::GetWindowDrawList();
        const ImVec2 p = ImGui::GetCursorScreenPos();
        const float w = ImGui::GetContentRegionAvail().x, h = 14.0f;
        const int n = maxDepth_ + 1;
        for (int d = 0; d < n; ++d) {
            const glm::vec3 c = depthColor(d, maxDepth_);
            const float x0 = p.x + w * float(d) / float(n), x1 = p.x + w * float(d + 1) / float(n);
            dl->AddRectFilled(ImVec2(x0, p.y), ImVec2(x1 - 1.0f, p.y + h),
                              ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, 1.0f)));
            char label[16];
            std::snprintf(label, sizeof label, "%d", d);
            const ImVec4 ink = (c.r + c.g + c.b) > 1.5f ? ImVec4(0, 0, 0, 1) : ImVec4(1, 1, 1, 1);
            dl->AddText(ImVec2(x0 + 2.0f, p.y), ImGui::ColorConvertFloat4ToU32(ink), label);
        }
        ImGui::Dummy(ImVec2(w, h));
    }

    void panelStatistics(PanelContext&) override {
        textWrapped(format("eps sampling: %d samples, %d tris, max depth %d", samples_, triangles_, maxDepth_));
    }

private:
    std::shared_ptr<const EpsSampling> eps_;
    GpuMesh mesh_, wire_;
    int samples_ = 0, triangles_ = 0, maxDepth_ = 0;
};

}  // namespace

std::unique_ptr<Layer> makeEpsLayer(const LayerSpec& spec) { return std::make_unique<EpsLayer>(spec); }

}  // namespace explorer
