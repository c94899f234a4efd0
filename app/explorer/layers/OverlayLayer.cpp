// "overlay": any mesh file (OBJ, OFF, PLY, STL) drawn over the scene as a shaded surface
// with its edges, e.g. the output of remesh, rates, sample or tessellate, to look at it
// against the limit surface and the medial axis. Read with core's reader (mesh/MeshIO.h,
// the same checks as for a control mesh's file, no validation: a triangle soup is fine);
// the file comes from --overlay FILE or the path field under the layer's row. Alias
// "overlay-shaded" shows it without edges (a mesh of 10^5+ triangles is all edges at
// screenshot size); "overlay-zebra" (or the colour choice in its row) with zebra stripes,
// the reflection lines of shaders/mesh.frag, from angle-weighted vertex normals of the file's
// mesh (base/VertexNormals.h), to judge a remesh's smoothness as the limit surface's zebra does.
#include "layers/Layer.h"
#include "PanelText.h"

#include "medialoop/base/VertexNormals.h"
#include "medialoop/mesh/MeshIO.h"

#include <imgui.h>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <limits>

namespace explorer {

using namespace medialoop;

namespace {

class OverlayLayer final : public Layer {
public:
    using Layer::Layer;

    std::vector<std::string> aliases() const override { return {"overlay-shaded", "overlay-zebra"}; }
    void applyAlias(const std::string& name) override {
        wire_ = false;
        zebra_ = name == "overlay-zebra";
    }

    std::string openFile(const std::string& path) override {
        std::snprintf(pathBuf_, sizeof pathBuf_, "%s", path.c_str());
        PolygonSoup soup;
        try {
            soup = readPolygonSoup(path);
        } catch (const std::exception& e) {
            error_ = std::string("overlay: ") + e.what();
            return error_;
        }
        // Polygons as triangle fans: the display needs triangles, a file may hold quads.
        TriMesh fans;
        fans.points = soup.points;
        for (const auto& poly : soup.polygons)
            for (std::size_t j = 1; j + 1 < poly.size(); ++j) fans.faces.push_back({poly[0], poly[j], poly[j + 1]});
        const std::vector<Vec3> normals = angleWeightedNormals(fans);
        std::vector<Vertex> tris, wire;
        glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
        long triangles = 0;
        for (const auto& poly : soup.polygons) {
            const std::size_t n = poly.size();
            for (std::size_t j = 0; j < n; ++j) {
                Vertex a, b;
                a.pos = toGlm(soup.points[std::size_t(poly[j])]);
                b.pos = toGlm(soup.points[std::size_t(poly[(j + 1) % n])]);
                wire.push_back(a);
                wire.push_back(b);
                lo = glm::min(lo, a.pos);
                hi = glm::max(hi, a.pos);
            }
            for (std::size_t j = 1; j + 1 < n; ++j) {
                for (std::size_t c : {std::size_t(0), j, j + 1}) {
                    Vertex v;
                    v.pos = toGlm(soup.points[std::size_t(poly[c])]);
                    v.normal = toGlm(normals[std::size_t(poly[c])]);
                    tris.push_back(v);
                }
                ++triangles;
            }
        }
        if (triangles == 0) {
            error_ = "overlay: " + path + " has no polygons with 3 or more vertices";
            return error_;
        }
        pendingTris_ = std::move(tris);
        pendingWire_ = std::move(wire);
        pending_ = true;
        lo_ = lo;
        hi_ = hi;
        path_ = path;
        triangles_ = triangles;
        vertices_ = long(soup.points.size());
        error_.clear();
        visible = true;
        available = true;
        return {};
    }

    void build(const PipelineResult&, const Scene&) override { upload(); }

    bool bounds(glm::vec3& lo, glm::vec3& hi) const override {
        if (!available) return false;
        lo = lo_;
        hi = hi_;
        return true;
    }

    void draw(DrawPass pass, DrawContext& ctx, const Scene&) const override {
        if (pass == DrawPass::Surfaces) {
            MeshStyle s;
            // Face normals facing the viewer: a file's orientation is unknown. Zebra needs the
            // vertex normals (a back-facing side is shown darker by the shader).
            s.flat = !zebra_;
            s.colorMode = zebra_ ? 3 : 0;
            s.stripes = float(stripes_);
            ctx.mesh(tris_, color, opacity, s);
        } else if (pass == DrawPass::Wireframes && wire_) {
            ctx.lines(wireMesh_, glm::vec3(0.1f), 0.6f, LineStyle{});
        }
    }

    bool hasOpacitySlider() const override { return true; }

    void panelRow(PanelContext&) override {
        upload();  // a file opened from the panel: the context is current here
        ImGui::SetNextItemWidth(-60.0f);
        const bool enter = ImGui::InputText("##overlay-path", pathBuf_, sizeof pathBuf_,
                                            ImGuiInputTextFlags_EnterReturnsTrue);
        if (ImGui::IsItemHovered() && pathBuf_[0]) ImGui::SetTooltip("%s", pathBuf_);
        ImGui::SameLine();
        if ((ImGui::SmallButton("open") || enter) && pathBuf_[0]) {
            openFile(pathBuf_);
            upload();
        }
        if (!error_.empty()) {
            const ImVec4 red(1.0f, 0.35f, 0.3f, 1.0f);
            textWrapped(error_, &red);
        } else if (available) {
            ImGui::Checkbox("overlay edges", &wire_);
            ImGui::SameLine();
            ImGui::Checkbox("zebra##overlay", &zebra_);
            if (zebra_) ImGui::SliderInt("overlay stripes", &stripes_, 2, 40, "%d", ImGuiSliderFlags_AlwaysClamp);
        }
    }

    void panelStatistics(PanelContext&) override {
        if (available)
            textWrapped(format("overlay %s: %ld triangles, %ld vertices",
                               std::filesystem::path(path_).filename().string().c_str(), triangles_, vertices_));
    }

private:
    void upload() {
        if (!pending_) return;
        pending_ = false;
        tris_.upload(pendingTris_, GL_TRIANGLES);
        wireMesh_.upload(pendingWire_, GL_LINES);
        pendingTris_.clear();
        pendingWire_.clear();
    }

    char pathBuf_[1024] = {};
    std::string path_, error_;
    // Read on the caller's thread (no GL context needed), uploaded at the next build() or
    // panel frame, when the renderer's context is current.
    std::vector<Vertex> pendingTris_, pendingWire_;
    bool pending_ = false;
    bool wire_ = true;
    bool zebra_ = false;
    int stripes_ = 8;
    GpuMesh tris_, wireMesh_;
    glm::vec3 lo_{0.0f}, hi_{0.0f};
    long triangles_ = 0, vertices_ = 0;
};

}  // namespace

std::unique_ptr<Layer> makeOverlayLayer(const LayerSpec& spec) { return std::make_unique<OverlayLayer>(spec); }

}  // namespace explorer
