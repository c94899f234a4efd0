// "medial-mesh": the clean medial mesh (medial/MedialMesh.h, issue 25), one sheet per part of
// the medial axis where the "ma-inner" soup covers each twice: its triangles coloured by the
// medial radius (viridis, log scale), its junction curves (edges of three or more sheets) in
// red, its rims (edges of one triangle) dark and its curve-like parts (edges of none) blue.
// Alias "medial-mesh-outer" shows the outer side's; "mat" the inner mesh simplified to N
// spheres (the count slider or --mat-spheres N; Q-MAT's sphere quadric error, topology kept);
// "mat-envelope" that with its envelope, the spheres, cones and slabs whose union reconstructs
// the surface, translucent over it.
#include "layers/Layer.h"
#include "PanelText.h"

#include "ColourBar.h"
#include "Colormap.h"

#include "medialoop/medial/MedialMeshCheck.h"
#include "medialoop/mesh/MeshIO.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace explorer {

using namespace medialoop;

namespace {

enum class Shown { Inner = 0, Outer = 1, Simplified = 2 };
constexpr int kMinSpheres = 10, kMaxSpheres = 5000;
const glm::vec3 kJunction(0.9f, 0.1f, 0.1f), kRim(0.15f, 0.15f, 0.18f), kLone(0.15f, 0.35f, 0.95f);

class MedialMeshLayer final : public Layer {
public:
    using Layer::Layer;

    std::vector<std::string> aliases() const override { return {"medial-mesh-outer", "mat", "mat-envelope"}; }
    void applyAlias(const std::string& name) override {
        shown_ = name == "medial-mesh-outer" ? Shown::Outer : Shown::Simplified;
        envelope_ = name == "mat-envelope";
    }
    int wantsMedialMesh() const override { return shown_ == Shown::Simplified ? spheres_ : 0; }

    bool setCount(int n) override {
        spheres_ = std::clamp(n, kMinSpheres, kMaxSpheres);
        return true;
    }
    int count() const override { return spheres_; }
    void copyChoices(const Layer& other) override {
        const auto* o = dynamic_cast<const MedialMeshLayer*>(&other);
        if (!o) return;
        shown_ = o->shown_;
        spheres_ = o->spheres_;
        envelope_ = o->envelope_;
    }

    void build(const PipelineResult& r, const Scene&) override {
        const MedialMesh* mesh = shown_ == Shown::Inner   ? r.medialMeshInner.get()
                                 : shown_ == Shown::Outer ? r.medialMeshOuter.get()
                                                          : r.medialMeshSimplified.get();
        const TriMesh* envelope = shown_ == Shown::Simplified ? r.medialEnvelope.get() : nullptr;
        diameter_ = r.surface ? r.surface->diameter() : 1.0;
        available = mesh != nullptr;
        if (mesh == builtMesh_ && envelope == builtEnvelope_) return;
        builtMesh_ = mesh;
        builtEnvelope_ = envelope;
        // Keep what the run owns alive while its GPU copy is drawn.
        owner_ = shown_ == Shown::Inner ? r.medialMeshInner : shown_ == Shown::Outer ? r.medialMeshOuter : r.medialMeshSimplified;
        envelopeOwner_ = shown_ == Shown::Simplified ? r.medialEnvelope : nullptr;
        rebuild();
    }

    void draw(DrawPass pass, DrawContext& ctx, const Scene&) const override {
        if (pass == DrawPass::Surfaces) {
            MeshStyle s;
            s.flat = true;
            s.colorMode = 1;
            ctx.mesh(triangles_, color, opacity, s);
            if (envelope_ && !envelopeMesh_.empty()) {
                MeshStyle e;
                e.flat = true;
                ctx.mesh(envelopeMesh_, glm::vec3(0.55f, 0.7f, 0.95f), std::min(opacity, 0.1f), e);
            }
        } else if (pass == DrawPass::Features) {
            LineStyle s;
            s.colorMode = 1;
            ctx.lines(lines_, color, 1.0f, s);
        }
    }

    std::vector<Legend> legends() const override {
        std::vector<Legend> out;
        if (logHi_ > logLo_) {
            Legend l;
            l.title = std::string(shownName()) + " medial mesh: radius (log)";
            l.units = "D";
            l.map = viridis;
            auto label = [](double lg) { return format("%.2g", std::pow(10.0, lg)); };
            l.lo = label(logLo_), l.mid = label(0.5 * (logLo_ + logHi_)), l.hi = label(logHi_);
            out.push_back(l);
        }
        if (topology_.vertices > 0) {
            Legend e;
            e.title = std::string(shownName()) + " medial mesh: edges";
            e.swatches = {{kJunction, format("junction (3+ sheets): %d", topology_.nonManifoldEdges)},
                          {kRim, format("rim: %d", topology_.rimEdges)},
                          {kLone, format("curve (no sheet): %d", topology_.loneEdges)}};
            out.push_back(e);
        }
        return out;
    }

    int exportObj(const std::string& prefix, const PipelineResult&) const override {
        if (!owner_) return 0;
        ObjWriteOptions o;
        o.header = std::string("medialoop-explorer: ") + shownName() + " medial mesh";
        writeObj(prefix + "-medial-mesh-" + (shown_ == Shown::Simplified ? "mat" : shownName()) + ".obj",
                 TriMesh{owner_->centres, owner_->triangles}, o);
        return 1;
    }

    bool hasOpacitySlider() const override { return true; }

    void panelRow(PanelContext&) override {
        ImGui::PushID(this);
        ImGui::Indent();
        if (!visible) ImGui::PushStyleVar(ImGuiStyleVar_Alpha, 0.5f);
        int c = int(shown_);
        ImGui::RadioButton("inner", &c, 0);
        ImGui::SameLine();
        ImGui::RadioButton("outer", &c, 1);
        ImGui::SameLine();
        ImGui::RadioButton("simplified (MAT)", &c, 2);
        shown_ = Shown(c);
        if (shown_ == Shown::Simplified) {
            int n = spheres_;
            if (ImGui::SliderInt("spheres", &n, kMinSpheres, kMaxSpheres, "%d",
                                 ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp))
                setCount(n);
            ImGui::Checkbox("envelope (spheres, cones, slabs)", &envelope_);
        }
        if (logHi_ > logLo_) {
            auto label = [](double lg) { return format("%.2g", std::pow(10.0, lg)); };
            colourBar(viridis, label(logLo_), label(0.5 * (logLo_ + logHi_)) + " D (log)", label(logHi_));
        }
        ImGui::TextColored(ImVec4(kJunction.r, kJunction.g, kJunction.b, 1), "junction");
        ImGui::SameLine();
        ImGui::TextColored(ImVec4(0.7f, 0.7f, 0.75f, 1), "rim (dark)");  // the lines' dark grey is unreadable here
        ImGui::SameLine();
        ImGui::TextColored(ImVec4(kLone.r, kLone.g, kLone.b, 1), "curve");
        if (!visible) ImGui::PopStyleVar();
        ImGui::Unindent();
        ImGui::PopID();
    }

    void panelStatistics(PanelContext&) override {
        if (topology_.vertices == 0) return;
        textWrapped(format("%s medial mesh: %d spheres, %d triangles, chi = %d, %d component%s", shownName(),
                           topology_.vertices, topology_.triangles, topology_.eulerCharacteristic, topology_.components,
                           topology_.components == 1 ? "" : "s"));
    }

private:
    const char* shownName() const { return shown_ == Shown::Inner ? "inner" : shown_ == Shown::Outer ? "outer" : "simplified"; }

    void rebuild() {
        triangles_.clear();
        lines_.clear();
        envelopeMesh_.clear();
        topology_ = {};
        logLo_ = logHi_ = 0;
        if (!builtMesh_) return;
        const MedialMesh& m = *builtMesh_;
        topology_ = medialMeshTopology(m);
        // The 2nd to 98th percentile of log10(r / D): a few radii near the surface would take
        // the whole map.
        std::vector<double> lg;
        for (double r : m.radii)
            if (r > 0) lg.push_back(std::log10(r / diameter_));
        if (!lg.empty()) {
            std::sort(lg.begin(), lg.end());
            logLo_ = lg[std::size_t(0.02 * double(lg.size() - 1))];
            logHi_ = lg[std::size_t(0.98 * double(lg.size() - 1))];
        }
        auto radiusColour = [&](int v) {
            const double r = m.radii[std::size_t(v)];
            if (!(r > 0) || !(logHi_ > logLo_)) return glm::vec4(viridis(0.5f), 1.0f);
            return glm::vec4(viridis(float((std::log10(r / diameter_) - logLo_) / (logHi_ - logLo_))), 1.0f);
        };
        std::vector<Vertex> tv;
        tv.reserve(m.triangles.size() * 3);
        std::map<std::array<int, 2>, int> trianglesAt;
        for (const auto& e : m.edges) trianglesAt[e] = 0;
        for (const Tri& t : m.triangles) {
            for (int k = 0; k < 3; ++k) {
                Vertex x;
                x.pos = toGlm(m.centres[std::size_t(t[std::size_t(k)])]);
                x.color = radiusColour(t[std::size_t(k)]);
                tv.push_back(x);
                ++trianglesAt[{std::min(t[std::size_t(k)], t[std::size_t((k + 1) % 3)]),
                               std::max(t[std::size_t(k)], t[std::size_t((k + 1) % 3)])}];
            }
        }
        triangles_.upload(tv, GL_TRIANGLES);
        std::vector<Vertex> lv;
        for (const auto& [e, n] : trianglesAt) {
            if (n == 2) continue;  // inside a sheet
            const glm::vec3 c = n == 0 ? kLone : n == 1 ? kRim : kJunction;
            for (int v : e) {
                Vertex x;
                x.pos = toGlm(m.centres[std::size_t(v)]);
                x.color = glm::vec4(c, 1.0f);
                lv.push_back(x);
            }
        }
        lines_.upload(lv, GL_LINES);
        if (builtEnvelope_) {
            std::vector<Vertex> ev;
            ev.reserve(builtEnvelope_->faces.size() * 3);
            for (const Tri& t : builtEnvelope_->faces)
                for (int v : t) {
                    Vertex x;
                    x.pos = toGlm(builtEnvelope_->points[std::size_t(v)]);
                    ev.push_back(x);
                }
            envelopeMesh_.upload(ev, GL_TRIANGLES);
        }
    }

    Shown shown_ = Shown::Inner;
    int spheres_ = 200;
    bool envelope_ = false;
    const MedialMesh* builtMesh_ = nullptr;
    const TriMesh* builtEnvelope_ = nullptr;
    std::shared_ptr<const MedialMesh> owner_;
    std::shared_ptr<const TriMesh> envelopeOwner_;
    MedialMeshTopology topology_;
    double diameter_ = 1, logLo_ = 0, logHi_ = 0;
    GpuMesh triangles_, lines_, envelopeMesh_;
};

}  // namespace

std::unique_ptr<Layer> makeMedialMeshLayer(const LayerSpec& spec) { return std::make_unique<MedialMeshLayer>(spec); }

}  // namespace explorer
