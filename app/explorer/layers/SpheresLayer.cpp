// "spheres": the picked foot point (Scene::pickedVertex) with its inner and outer medial
// spheres (in the MA layers' colours), the foot point (yellow), the normal line to the
// centres, the second touch points; and the "Medial spheres" readout in the panel.
#include "layers/Layer.h"
#include "layers/Scene.h"
#include "PanelText.h"

#include "medialoop/medial/MedialSpheres.h"

#include <imgui.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace explorer {

using namespace medialoop;

namespace {

struct PickInfo {
    bool valid = false;
    int vertex = -1;  // foot-point tessellation vertex
    int patch = -1;   // its place on the surface, which a rerun keeps (Scene::pickedAnchor)
    double u = 0, v = 0;
    glm::vec3 foot{0.0f}, normal{0.0f};
    bool hasSpheres = false;
    MedialSphere inner, outer;
    bool hasLfs = false;
    double lfs = 0;
};

// lfs at foot sample S from the worker's display lfs: the display vertex evaluated by the
// same patch at the same (u, v) is the same point. False if the display has no such vertex.
bool displayLfsAt(const PipelineResult& r, const SurfaceSample& s, double& lfs) {
    if (!r.display || !r.displayLfs || std::size_t(s.patch) >= r.display->patchUV.size()) return false;
    const Tessellation& d = *r.display;
    const auto& uv = d.patchUV[std::size_t(s.patch)];
    for (std::size_t j = 0; j < uv.size(); ++j)
        if (std::abs(uv[j].x() - s.u) < 1e-12 && std::abs(uv[j].y() - s.v) < 1e-12) {
            const int g = d.patchVertexIds[std::size_t(s.patch)][j];
            if (std::size_t(g) >= r.displayLfs->size()) return false;
            lfs = (*r.displayLfs)[std::size_t(g)];
            return true;
        }
    return false;
}

const glm::vec3& layerColor(const Scene& scene, const char* key) {
    static const glm::vec3 white(1.0f);
    const Layer* l = scene.find(key);
    return l ? l->color : white;
}

class SpheresLayer final : public Layer {
public:
    using Layer::Layer;

    void build(const PipelineResult& r, const Scene&) override {
        available = r.spheres && r.foot;
        if (sphere_.empty()) sphere_.upload(unitSphereTriangles(3), GL_TRIANGLES);
    }

    void picked(const PipelineResult& r, const Scene& scene) override {
        pick_ = PickInfo{};
        diameter_ = r.surface ? r.surface->diameter() : r.mesh ? r.mesh->stats.diameter : 1.0;  // the growth replay's D
        points_.clear();
        lines_.clear();
        const int v = scene.pickedVertex();
        if (v < 0 || !r.foot || v >= int(r.foot->vertices.size())) return;
        pick_.valid = true;
        pick_.vertex = v;
        const SurfaceSample& s = r.foot->vertices[std::size_t(v)];
        pick_.patch = s.patch;
        pick_.u = s.u;
        pick_.v = s.v;
        pick_.foot = toGlm(s.geom.p);
        pick_.normal = toGlm(s.geom.normal());
        std::vector<Vertex> pts, lines;
        auto point = [&](const glm::vec3& p, const glm::vec3& c) {
            Vertex x;
            x.pos = p;
            x.color = glm::vec4(c, 1.0f);
            pts.push_back(x);
        };
        auto line = [&](const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
            Vertex x, y;
            x.pos = a;
            y.pos = b;
            x.color = y.color = glm::vec4(c, 1.0f);
            lines.push_back(x);
            lines.push_back(y);
        };
        point(pick_.foot, glm::vec3(1.0f, 1.0f, 0.2f));
        const glm::vec3 ci = layerColor(scene, "ma-inner"), co = layerColor(scene, "ma-outer");
        glm::vec3 innerEnd = pick_.foot - 0.25f * scene.size() * pick_.normal;
        glm::vec3 outerEnd = pick_.foot + 0.25f * scene.size() * pick_.normal;
        if (r.spheres && std::size_t(v) < r.spheres->inner.size() && std::size_t(v) < r.spheres->outer.size()) {
            pick_.hasSpheres = true;
            pick_.inner = r.spheres->inner[std::size_t(v)];
            pick_.outer = r.spheres->outer[std::size_t(v)];
            innerEnd = toGlm(pick_.inner.centre);
            point(innerEnd, ci);
            if (pick_.inner.touchPatch >= 0) point(toGlm(pick_.inner.touch), glm::mix(ci, glm::vec3(1), 0.4f));
            if (pick_.outer.status != SphereStatus::Unbounded) {
                outerEnd = toGlm(pick_.outer.centre);
                point(outerEnd, co);
                if (pick_.outer.touchPatch >= 0) point(toGlm(pick_.outer.touch), glm::mix(co, glm::vec3(1), 0.4f));
            }
        }
        line(pick_.foot, innerEnd, ci);
        line(pick_.foot, outerEnd, co);
        // The worker's lfs at the display vertex on the foot point; else one oracle query
        // (a closest-point query in each soup's AABB tree).
        if (displayLfsAt(r, s, pick_.lfs)) {
            pick_.hasLfs = true;
        } else if (r.lfs) {
            pick_.hasLfs = true;
            pick_.lfs = r.lfs->lfs(s.geom.p);
        }
        points_.upload(pts, GL_POINTS);
        lines_.upload(lines, GL_LINES);
    }

    void draw(DrawPass pass, DrawContext& ctx, const Scene& scene) const override {
        if (pass != DrawPass::Overlay || !pick_.valid) return;
        if (pick_.hasSpheres) {
            auto drawSphere = [&](const MedialSphere& m, const glm::vec3& c) {
                if (m.status == SphereStatus::Unbounded || !(m.radius > 0)) return;
                MeshStyle s;
                s.model = glm::scale(glm::translate(glm::mat4(1.0f), toGlm(m.centre)), glm::vec3(float(m.radius)));
                ctx.mesh(sphere_, c, opacity, s);
            };
            glEnable(GL_CULL_FACE);  // transparent spheres: back faces then front faces
            for (GLenum face : {GL_FRONT, GL_BACK}) {
                glCullFace(face);
                drawSphere(pick_.inner, layerColor(scene, "ma-inner"));
                drawSphere(pick_.outer, layerColor(scene, "ma-outer"));
            }
            glDisable(GL_CULL_FACE);
        }
        // Markers always on top of the surface they sit on, at full opacity.
        LineStyle s;
        s.colorMode = 1;
        ctx.lines(lines_, color, 1.0f, s);
        s.pointSize = ctx.pointSize;
        s.roundPoints = true;
        s.depthBias = 2e-3f;
        ctx.lines(points_, color, 1.0f, s);
    }

    bool hasOpacitySlider() const override { return true; }

    void panelSection(PanelContext& ctx) override {
        if (!ImGui::CollapsingHeader("Medial spheres (click the surface)", ImGuiTreeNodeFlags_DefaultOpen)) return;
        const PickInfo& p = pick_;
        if (!p.valid) {
            ImGui::TextDisabled("no foot point picked");
            return;
        }
        textWrapped(format("foot vertex %d on patch %d at (u, v) = (%.4g, %.4g)", p.vertex, p.patch, p.u, p.v));
        textWrapped(format("foot (%.4g, %.4g, %.4g)", double(p.foot.x), double(p.foot.y), double(p.foot.z)));
        textWrapped(format("normal (%.3f, %.3f, %.3f)", double(p.normal.x), double(p.normal.y), double(p.normal.z)));
        if (p.hasSpheres) {
            for (int side = 0; side < 2; ++side) {
                const MedialSphere& s = side == 0 ? p.inner : p.outer;
                if (s.status == SphereStatus::Unbounded) {
                    textWrapped(format("%s: unbounded", side == 0 ? "inner" : "outer"));
                    continue;
                }
                // In units of D, as the growth replay and the readout say it (issue 23).
                textWrapped(format("%s: r = %.6g D (%s, %d it)", side == 0 ? "inner" : "outer", s.radius / diameter_,
                                   toString(s.status), s.iterations));
                textWrapped(format("   touch (%.4g, %.4g, %.4g) on patch %d", s.touch.x(), s.touch.y(), s.touch.z(),
                                   s.touchPatch));
            }
        } else {
            ImGui::TextDisabled("no spheres computed");
        }
        if (p.hasLfs) textWrapped(format("lfs = %.6g D", p.lfs / diameter_));
        if (ctx.framePick && ImGui::SmallButton("frame the pick (C)")) ctx.framePick();
    }

    // For figures (--readout): the pick in a few lines, radii and lfs in units of D.
    std::vector<std::string> readout() const override {
        const PickInfo& p = pick_;
        if (!p.valid) return {};
        std::vector<std::string> lines;
        lines.push_back(format("foot (%.4g, %.4g, %.4g)", double(p.foot.x), double(p.foot.y), double(p.foot.z)));
        lines.push_back(format("patch %d, (u, v) = (%.4g, %.4g)", p.patch, p.u, p.v));
        if (p.hasSpheres)
            for (int side = 0; side < 2; ++side) {
                const MedialSphere& s = side == 0 ? p.inner : p.outer;
                const char* name = side == 0 ? "inner" : "outer";
                lines.push_back(s.status == SphereStatus::Unbounded
                                    ? format("%s r: unbounded", name)
                                    : format("%s r = %.4g D (%s)", name, s.radius / diameter_, toString(s.status)));
            }
        if (p.hasLfs) lines.push_back(format("lfs = %.4g D", p.lfs / diameter_));
        return lines;
    }

private:
    PickInfo pick_;
    double diameter_ = 1.0;  // D, the readout's unit
    GpuMesh points_, lines_, sphere_;
};

}  // namespace

std::unique_ptr<Layer> makeSpheresLayer(const LayerSpec& spec) { return std::make_unique<SpheresLayer>(spec); }

}  // namespace explorer
