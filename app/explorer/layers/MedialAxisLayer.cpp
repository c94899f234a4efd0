// "ma-inner" / "ma-outer": one side's medial-axis soup (MedialAxis::inner / outer), flat
// shaded; the outer one is clipped to the outer-MA box. One class, parameterised by side.
#include "layers/Layer.h"

#include "medialoop/medial/MedialAxis.h"
#include "medialoop/mesh/MeshIO.h"

#include <imgui.h>

#include <algorithm>
#include <array>

namespace explorer {

using namespace medialoop;

namespace {

enum class Side { Inner, Outer };

class MedialAxisLayer final : public Layer {
public:
    MedialAxisLayer(const LayerSpec& spec, Side side) : Layer(spec), side_(side) {}

    void build(const PipelineResult& r, const Scene&) override {
        if (r.axis != axis_) {
            axis_ = r.axis;
            soup_.clear();
            triangles_ = dropped_ = 0;
            available = false;
            if (axis_) buildSoup(side_ == Side::Inner ? axis_->inner : axis_->outer);
        }
        if (r.spheres != spheres_) {
            spheres_ = r.spheres;
            status_.fill(0);
            if (spheres_)
                for (const auto& s : side_ == Side::Inner ? spheres_->inner : spheres_->outer)
                    ++status_[std::min<std::size_t>(std::size_t(s.status), kSphereStatusCount - 1)];
        }
    }

    void draw(DrawPass pass, DrawContext& ctx, const Scene&) const override {
        if (pass != DrawPass::Surfaces) return;
        MeshStyle s;
        s.flat = true;
        s.boxClip = side_ == Side::Outer;
        ctx.mesh(soup_, color, opacity, s);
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

    void panelStatistics(PanelContext&) override {
        ImGui::Text("%s MA: %d tris (%d dropped)", name(), triangles_, dropped_);
        ImGui::Text("%s spheres: conv %d unb %d focal %d sing %d cap %d", name(), status_[0], status_[1], status_[2],
                    status_[4], status_[3]);
    }

private:
    const char* name() const { return side_ == Side::Inner ? "inner" : "outer"; }

    void buildSoup(const MedialSoup& s) {
        std::vector<Vertex> v;
        v.reserve(s.triangles.size() * 3);
        for (const Tri& t : s.triangles) {
            const glm::vec3 a = toGlm(s.points[std::size_t(t[0])]), b = toGlm(s.points[std::size_t(t[1])]),
                            c = toGlm(s.points[std::size_t(t[2])]);
            glm::vec3 n = glm::cross(b - a, c - a);
            const float len = glm::length(n);
            n = len > 0 ? n / len : glm::vec3(0, 0, 1);
            for (const glm::vec3& p : {a, b, c}) {
                Vertex x;
                x.pos = p;
                x.normal = n;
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
    GpuMesh soup_;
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
