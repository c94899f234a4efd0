#pragma once
// The slice view (issue 14, teaching): the clipping plane's cross-section of the limit
// surface (the display tessellation) and of both MA soups, with the medial discs of foot
// points near the plane and of the picked foot point, in an ImGui window drawn with
// ImDrawList at equal axis scale, with a scale bar in units of D and a legend, so that the MA
// of the 2D section reads like a textbook figure. The geometry is core's
// (base/PlaneSection.h, medial/SliceDiscs.h); this class caches it per plane and draws it.
#include "GpuMesh.h"

#include "medialoop/base/PlaneSection.h"
#include "medialoop/medial/SliceDiscs.h"
#include "medialoop/pipeline/Pipeline.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace explorer {

struct SliceStyle {
    glm::vec3 inner{1, 0, 0}, outer{0, 0, 1};  // the MA layers' colours
    double diameter = 1;                      // D, the scale bar's unit
    glm::vec3 boxLo{-1e30f}, boxHi{1e30f};    // the outer-MA box: outer curves are cut to it
    std::string planeLabel;                   // azimuth, elevation, offset
    bool hideTimings = false;
};

class SliceView {
public:
    bool open = false;
    int discCount = 24;  // foot points near the plane with discs (farthest-point thinned)
    bool innerDiscs = true, outerDiscs = true;

    // Width of the window at the right of a W x H framebuffer, 0 when closed: the 3D view
    // keeps the rest.
    int width(int w, int h) const;
    // Recomputes the sections when R's geometry, the plane, the pick, the disc settings or
    // the outer box changed (each cut is one pass over the triangles, on the UI thread).
    void update(const medialoop::PipelineResult& r, const medialoop::Plane& plane, int pickedVertex,
                const SliceStyle& style);
    void draw(int w, int h, const SliceStyle& style);
    // The figure as SVG (world units, the frame of the 2D view without zoom); throws
    // std::runtime_error. The window's Export SVG button sets EXPORTREQUESTED.
    // The slice as SVG text (throws if the plane misses the surface), and written atomically.
    std::string svgText(const SliceStyle& style) const;
    void writeSvg(const std::string& path, const SliceStyle& style) const;
    bool exportRequested = false;
    // In the panel: the toggle (beside the clipping plane's), the disc settings when open.
    void panelToggle();
    void panelSettings();

    // The last update()'s section curves and discs as coloured line segments (GL_LINES pairs)
    // in the plane, in world coordinates, for the 3D view's slice layer (layers/SliceLayer):
    // surface curves dark grey, MA curves and discs in the MA layers' colours (discs paler).
    // Nudged by 1e-4 D to the kept side, so that the clipping plane does not cut them away.
    std::vector<Vertex> lines3d() const;
    std::uint64_t generation() const { return generation_; }  // changes with every recomputation

    // What the last update() found (tests, statistics).
    std::size_t surfaceCurves() const { return surface_.size(); }
    std::size_t discs() const { return discs_.size(); }

private:
    struct Curve {
        std::vector<glm::vec2> points;  // plane coordinates (u, v)
        bool closed = false;
    };
    struct Disc {
        glm::vec2 foot{0.0f};
        bool hasInner = false, hasOuter = false;
        glm::vec2 innerCentre{0.0f}, outerCentre{0.0f};
        float innerRadius = 0, outerRadius = 0;
    };
    struct Key {
        const void* display = nullptr;
        const void* axis = nullptr;
        const void* spheres = nullptr;
        medialoop::Vec3 normal = medialoop::Vec3::Zero();
        double offset = 0;
        int picked = -1, discCount = 0;
        glm::vec3 boxLo{0.0f}, boxHi{0.0f};
        bool operator==(const Key& o) const;
    };
    glm::vec2 toPlane(const medialoop::Vec3& p) const;
    void addCurves(const medialoop::PlaneSection& s, std::vector<Curve>& out, const SliceStyle* box) const;
    Disc toDisc(const medialoop::SliceDisc& d) const;
    void drawFigure(const glm::vec2& p0, const glm::vec2& size, const SliceStyle& style);

    Key key_;
    bool computed_ = false;
    std::uint64_t generation_ = 0;
    glm::vec3 innerColour_{1, 0, 0}, outerColour_{0, 0, 1};
    double diameter_ = 1;
    medialoop::Vec3 u_ = medialoop::Vec3::UnitX(), v_ = medialoop::Vec3::UnitY(), origin_ = medialoop::Vec3::Zero();
    std::vector<Curve> surface_, inner_, outer_;
    std::vector<Disc> discs_;
    bool hasPick_ = false;
    Disc pick_;
    double pickDistance_ = 0;
    double band_ = 0;
    double cutMs_ = 0;  // the last update()'s sections and discs
    glm::vec2 lo_{0.0f}, hi_{0.0f};  // the surface curves' box, what the figure frames
    float zoom_ = 1.0f;
    glm::vec2 pan_{0.0f};  // pixels
};

}  // namespace explorer
