// "eps": the eps-sampled mesh, flat triangles coloured by the recursion depth of their
// deepest corner (depth 0 = control vertex; viridis steps over 0..max depth), with its
// edges, and a depth legend under its row in the panel; or (alias "eps-zebra", the colour
// choice in its row) shaded with zebra stripes, the reflection lines of shaders/mesh.frag, from
// angle-weighted vertex normals of the mesh itself (base/VertexNormals.h): the output has no limit
// normals, and its own are what show how smoothly its facets follow the surface.
#include "layers/Layer.h"
#include "PanelText.h"

#include "Colormap.h"

#include "medialoop/base/VertexNormals.h"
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

    std::vector<std::string> aliases() const override { return {"eps-zebra"}; }
    void applyAlias(const std::string&) override { zebra_ = true; }
    bool wantsSampling() const override { return true; }

    void build(const PipelineResult& r, const Scene&) override {
        if (r.eps == eps_) return;
        eps_ = r.eps;
        mesh_.clear();
        wire_.clear();
        samples_ = triangles_ = maxDepth_ = 0;
        available = false;
        if (!eps_) return;
        const EpsSampling& e = *eps_;
        const std::vector<Vec3> normals = angleWeightedNormals(e.mesh());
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
                x.normal = toGlm(normals[std::size_t(t[c])]);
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
            s.colorMode = zebra_ ? 3 : 1;
            s.flat = !zebra_;  // the depth colouring shows the facets; zebra the vertex normals
            s.stripes = float(stripes_);
            ctx.mesh(mesh_, color, opacity, s);
        } else if (pass == DrawPass::Wireframes && !zebra_) {
            ctx.lines(wire_, glm::vec3(0.1f), 0.5f, LineStyle{});
        }
    }

    // One swatch per recursion depth, in the layer's colours, labelled with the depth.
    void panelRow(PanelContext&) override {
        // Also while unticked: the rows below keep their place under the mouse.
        if (samples_ <= 0 || maxDepth_ < 0) return;
        ImGui::PushID(this);
        int mode = zebra_ ? 1 : 0;
        const char* modes[] = {"recursion depth", "zebra (reflection lines)"};
        if (ImGui::Combo("eps colour", &mode, modes, 2)) zebra_ = mode == 1;
        if (zebra_) ImGui::SliderInt("eps stripes", &stripes_, 2, 40, "%d", ImGuiSliderFlags_AlwaysClamp);
        ImGui::PopID();
        if (zebra_) return;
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
    bool zebra_ = false;
    int stripes_ = 8;
};

}  // namespace

std::unique_ptr<Layer> makeEpsLayer(const LayerSpec& spec) { return std::make_unique<EpsLayer>(spec); }

}  // namespace explorer
