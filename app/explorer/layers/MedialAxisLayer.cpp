// "ma-inner" / "ma-outer": one side's medial-axis soup (MedialAxis::inner / outer), flat
// shaded; the outer one is clipped to the outer-MA box. One class, parameterised by side.
// Colouring "sphere status" (aliases "ma-inner-status" / "ma-outer-status") colours every
// soup vertex by its sphere's SphereStatus and marks the medial points of focal and singular
// spheres, the ones to distrust near extraordinary vertices. Colouring "radius" (aliases
// "ma-inner-radius" / "ma-outer-radius") shows the medial axis transform's second half, the
// radius function, in viridis on a log scale (radii span decades towards the surface).
#include "layers/Layer.h"
#include "PanelText.h"

#include "ColourBar.h"
#include "Colormap.h"

#include "medialoop/medial/MedialAxis.h"
#include "medialoop/mesh/MeshIO.h"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace explorer {

using namespace medialoop;

namespace {

enum class Side { Inner, Outer };
enum class Colouring { Layer, Status, Radius };

class MedialAxisLayer final : public Layer {
public:
    MedialAxisLayer(const LayerSpec& spec, Side side) : Layer(spec), side_(side) {}

    std::vector<std::string> aliases() const override {
        const std::string k = side_ == Side::Inner ? "ma-inner" : "ma-outer";
        return {k + "-status", k + "-radius"};
    }
    void applyAlias(const std::string& name) override {
        colouring_ = name.size() > 7 && name.compare(name.size() - 7, 7, "-radius") == 0 ? Colouring::Radius : Colouring::Status;
    }

    void copyChoices(const Layer& other) override {
        const auto* o = dynamic_cast<const MedialAxisLayer*>(&other);
        if (!o || o->colouring_ == colouring_) return;
        colouring_ = o->colouring_;
        if (axis_) rebuild();  // the colours are the vertices'
    }

    std::vector<Legend> legends() const override {
        Legend l;
        if (colouring_ == Colouring::Status && vertexIsFootPoint_) {
            l.title = std::string(name()) + " MA: sphere status";
            const char* names[] = {"converged", "unbounded", "focal (marker)", "iteration cap", "singular (marker)"};
            for (int i = 0; i < kSphereStatusCount; ++i) {
                if (i == 1) continue;  // unbounded spheres have no soup vertex
                const glm::vec3 c = i == 0 ? 0.55f * color + 0.3f : sphereStatusColor(i);
                l.swatches.emplace_back(c, format("%s: %d", names[i], status_[std::size_t(i)]));
            }
            return {l};
        }
        if (colouring_ == Colouring::Radius && logHi_ > logLo_) {
            l.title = std::string(name()) + " medial radius (log)";
            l.units = "D";
            l.map = viridis;
            auto label = [](double lg) { return format("%.2g", std::pow(10.0, lg)); };
            l.lo = label(logLo_), l.mid = label(0.5 * (logLo_ + logHi_)), l.hi = label(logHi_);
            return {l};
        }
        return {};
    }

    void build(const PipelineResult& r, const Scene&) override {
        const bool changed = r.axis != axis_ || r.spheres != spheres_;
        if (r.spheres != spheres_) {
            spheres_ = r.spheres;
            status_.fill(0);
            if (spheres_)
                for (const auto& s : sideSpheres())
                    ++status_[std::min<std::size_t>(std::size_t(s.status), kSphereStatusCount - 1)];
        }
        if (r.axis != axis_) {
            axis_ = r.axis;
            triangles_ = dropped_ = 0;
            // Power crust's complex has the distinct poles as vertices, not one per foot point:
            // its soup vertices have no sphere of the same index to take a status from.
            vertexIsFootPoint_ = r.params.method != MedialMethod::PowerShape;
        }
        diameter_ = r.surface ? r.surface->diameter() : 1.0;
        if (!changed && builtColouring_ == colouring_) return;
        rebuild();
    }

    void draw(DrawPass pass, DrawContext& ctx, const Scene&) const override {
        if (pass == DrawPass::Surfaces) {
            MeshStyle s;
            s.flat = true;
            s.boxClip = side_ == Side::Outer;
            s.colorMode = colouring_ == Colouring::Layer ? 0 : 1;
            ctx.mesh(soup_, color, opacity, s);
        } else if (pass == DrawPass::Features && colouring_ == Colouring::Status) {
            LineStyle s;
            s.colorMode = 1;
            s.pointSize = 0.8f * ctx.pointSize;
            s.roundPoints = true;
            s.depthBias = 2e-3f;
            ctx.lines(markers_, color, 1.0f, s);
        }
    }

    int exportObj(const std::string& prefix, const PipelineResult& r) const override {
        if (!r.axis) return 0;
        const MedialSoup& s = side_ == Side::Inner ? r.axis->inner : r.axis->outer;
        TriMesh m{s.points, s.triangles};
        ObjWriteOptions o;
        o.header = std::string("medialoop-explorer: ") + name() + " medial axis soup";
        writeObj(prefix + (side_ == Side::Inner ? "-ma-inner.obj" : "-ma-outer.obj"), m, o);
        return 1;
    }

    bool hasOpacitySlider() const override { return true; }

    // Also while unticked (greyed): the rows below keep their place under the mouse.
    void panelRow(PanelContext&) override {
        ImGui::Indent();
        if (!visible) ImGui::PushStyleVar(ImGuiStyleVar_Alpha, 0.5f);
        int c = int(colouring_);
        ImGui::RadioButton("plain", &c, 0);
        ImGui::SameLine();
        ImGui::RadioButton("sphere status", &c, 1);
        ImGui::SameLine();
        ImGui::RadioButton("radius", &c, 2);
        if (Colouring(c) != colouring_) {
            colouring_ = Colouring(c);
            rebuild();  // the colours are the vertices'
        }
        if (colouring_ == Colouring::Radius && logHi_ > logLo_) {
            auto label = [](double lg) { return format("%.2g", std::pow(10.0, lg)); };
            colourBar(viridis, label(logLo_), label(0.5 * (logLo_ + logHi_)) + " D (log)", label(logHi_));
        }
        if (colouring_ == Colouring::Status) {
            // On a line of its own under the radio buttons: after them it ran past the panel's
            // edge ("conv f").
            const char* names[] = {"converged", "unb", "focal", "cap", "singular"};
            bool first = true;
            for (int i = 0; i < kSphereStatusCount; ++i) {
                if (i == 1) continue;  // unbounded spheres have no soup vertex
                const glm::vec3 c = i == 0 ? 0.55f * color + 0.3f : sphereStatusColor(i);
                if (!first) ImGui::SameLine();
                first = false;
                ImGui::TextColored(ImVec4(c.r, c.g, c.b, 1.0f), "%s", names[i]);
            }
        }
        if (!visible) ImGui::PopStyleVar();
        ImGui::Unindent();
    }

    void panelStatistics(PanelContext&) override {
        textWrapped(format("%s MA: %d tris (%d dropped)", name(), triangles_, dropped_));
        textWrapped(format("%s spheres: conv %d unb %d focal %d sing %d cap %d", name(), status_[0], status_[1], status_[2],
                    status_[4], status_[3]));
    }

private:
    const char* name() const { return side_ == Side::Inner ? "inner" : "outer"; }
    const std::vector<MedialSphere>& sideSpheres() const {
        return side_ == Side::Inner ? spheres_->inner : spheres_->outer;
    }

    void rebuild() {
        soup_.clear();
        markers_.clear();
        available = false;
        builtColouring_ = colouring_;
        if (axis_) buildSoup(side_ == Side::Inner ? axis_->inner : axis_->outer);
    }

    // The radius range shown: the 2nd to 98th percentile of log10(r / D) over the soup's
    // vertices, so that a few radii near the surface do not take the whole map.
    void radiusRange(const MedialSoup& s) {
        std::vector<double> lg;
        for (double r : s.radii)
            if (r > 0 && std::isfinite(r)) lg.push_back(std::log10(r / diameter_));
        logLo_ = logHi_ = 0;
        if (lg.empty()) return;
        std::sort(lg.begin(), lg.end());
        logLo_ = lg[std::size_t(0.02 * double(lg.size() - 1))];
        logHi_ = lg[std::size_t(0.98 * double(lg.size() - 1))];
    }

    glm::vec4 vertexColor(const MedialSoup& s, std::size_t i) const {
        if (colouring_ != Colouring::Radius) return statusColor(i);
        const double r = i < s.radii.size() ? s.radii[i] : 0;
        if (!(r > 0) || !(logHi_ > logLo_)) return glm::vec4(viridis(0.0f), 1.0f);
        return glm::vec4(viridis(float((std::log10(r / diameter_) - logLo_) / (logHi_ - logLo_))), 1.0f);
    }

    // Soup vertex I's colour by status (the layer colour for converged spheres).
    glm::vec4 statusColor(std::size_t i) const {
        if (!spheres_ || !vertexIsFootPoint_ || i >= sideSpheres().size()) return glm::vec4(color, 1.0f);
        const int st = int(sideSpheres()[i].status);
        return glm::vec4(st == 0 ? 0.55f * color + 0.3f : sphereStatusColor(st), 1.0f);
    }

    void buildSoup(const MedialSoup& s) {
        std::vector<Vertex> v;
        v.reserve(s.triangles.size() * 3);
        std::vector<Vertex> marks;
        if (spheres_ && vertexIsFootPoint_) {
            const auto& spheres = sideSpheres();
            for (std::size_t i = 0; i < spheres.size() && i < s.points.size(); ++i)
                if (spheres[i].status == SphereStatus::Focal || spheres[i].status == SphereStatus::Singular) {
                    Vertex m;
                    m.pos = toGlm(s.points[i]);
                    m.color = glm::vec4(sphereStatusColor(int(spheres[i].status)), 1.0f);
                    marks.push_back(m);
                }
        }
        markers_.upload(marks, GL_POINTS);
        radiusRange(s);
        for (const Tri& t : s.triangles) {
            const glm::vec3 a = toGlm(s.points[std::size_t(t[0])]), b = toGlm(s.points[std::size_t(t[1])]),
                            c = toGlm(s.points[std::size_t(t[2])]);
            glm::vec3 n = glm::cross(b - a, c - a);
            const float len = glm::length(n);
            n = len > 0 ? n / len : glm::vec3(0, 0, 1);
            for (std::size_t k = 0; k < 3; ++k) {
                Vertex x;
                x.pos = k == 0 ? a : k == 1 ? b : c;
                x.normal = n;
                x.color = vertexColor(s, std::size_t(t[k]));
                v.push_back(x);
            }
        }
        soup_.upload(v, GL_TRIANGLES);
        triangles_ = int(s.triangles.size());
        dropped_ = s.droppedTriangles;
        available = triangles_ > 0;
    }

    Side side_;
    std::shared_ptr<const MedialAxis> axis_;
    std::shared_ptr<const MedialSpheres> spheres_;
    GpuMesh soup_, markers_;  // markers: medial points of focal and singular spheres
    Colouring colouring_ = Colouring::Layer, builtColouring_ = Colouring::Layer;
    double diameter_ = 1, logLo_ = 0, logHi_ = 0;  // log10 of the radius range shown, in D
    bool vertexIsFootPoint_ = true;  // soup vertex i is foot point i's medial point
    int triangles_ = 0, dropped_ = 0;
    std::array<int, kSphereStatusCount> status_{};  // spheres of this side, by SphereStatus
};

}  // namespace

std::unique_ptr<Layer> makeInnerMedialAxisLayer(const LayerSpec& spec) {
    return std::make_unique<MedialAxisLayer>(spec, Side::Inner);
}
std::unique_ptr<Layer> makeOuterMedialAxisLayer(const LayerSpec& spec) {
    return std::make_unique<MedialAxisLayer>(spec, Side::Outer);
}

}  // namespace explorer
