#include "SliceView.h"
#include "medialoop/base/AtomicFile.h"

#include "PanelText.h"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace explorer {

using namespace medialoop;

namespace {

ImU32 colour(const glm::vec3& c, float alpha = 1.0f) {
    return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, alpha));
}

const glm::vec3 kSurfaceColour(0.08f, 0.08f, 0.1f), kPickColour(1.0f, 0.8f, 0.0f);
constexpr float kLegendHeight = 46.0f;  // two rows under the figure

bool inside(const Vec3& p, const SliceStyle& box) {
    return p.x() >= box.boxLo.x && p.y() >= box.boxLo.y && p.z() >= box.boxLo.z && p.x() <= box.boxHi.x &&
           p.y() <= box.boxHi.y && p.z() <= box.boxHi.z;
}

// Largest 1, 2 or 5 times a power of ten not above X (> 0).
double niceBelow(double x) {
    const double p = std::pow(10.0, std::floor(std::log10(x)));
    for (double m : {5.0, 2.0, 1.0})
        if (m * p <= x) return m * p;
    return p;
}

}  // namespace

bool SliceView::Key::operator==(const Key& o) const {
    return display == o.display && axis == o.axis && spheres == o.spheres && normal == o.normal &&
           offset == o.offset && picked == o.picked && discCount == o.discCount && boxLo == o.boxLo && boxHi == o.boxHi;
}

int SliceView::width(int w, int h) const {
    if (!open) return 0;
    return std::max(200, std::min(int(0.42f * float(w)), h - 16));
}

glm::vec2 SliceView::toPlane(const Vec3& p) const {
    const Vec3 d = p - origin_;
    return glm::vec2(float(u_.dot(d)), float(v_.dot(d)));
}

// BOX set: the curve is cut where it leaves the box (as the 3D view clips the outer MA), the
// pieces open.
void SliceView::addCurves(const PlaneSection& s, std::vector<Curve>& out, const SliceStyle* box) const {
    for (const SectionPolyline& l : s.polylines) {
        Curve c;
        bool cut = false;
        for (const Vec3& p : l.points) {
            if (box && !inside(p, *box)) {
                if (c.points.size() >= 2) out.push_back(c);
                c.points.clear();
                cut = true;
                continue;
            }
            c.points.push_back(toPlane(p));
        }
        c.closed = l.closed && !cut;
        if (c.points.size() >= 2) out.push_back(c);
    }
}

SliceView::Disc SliceView::toDisc(const SliceDisc& d) const {
    Disc o;
    o.foot = toPlane(d.foot);
    if (d.inner) o.hasInner = true, o.innerCentre = toPlane(d.inner->centre), o.innerRadius = float(d.inner->radius);
    if (d.outer) o.hasOuter = true, o.outerCentre = toPlane(d.outer->centre), o.outerRadius = float(d.outer->radius);
    return o;
}

void SliceView::update(const PipelineResult& r, const Plane& plane, int pickedVertex, const SliceStyle& style) {
    Key k;
    k.display = r.display.get();
    k.axis = r.axis.get();
    k.spheres = r.spheres.get();
    k.normal = plane.normal;
    k.offset = plane.offset;
    k.picked = pickedVertex;
    k.discCount = discCount;
    k.boxLo = style.boxLo;
    k.boxHi = style.boxHi;
    if (computed_ && k == key_) return;
    key_ = k;
    computed_ = true;
    ++generation_;
    innerColour_ = style.inner, outerColour_ = style.outer, diameter_ = style.diameter;
    const auto t0 = std::chrono::steady_clock::now();
    planeAxes(plane, u_, v_);
    origin_ = plane.offset * plane.normal;
    surface_.clear();
    inner_.clear();
    outer_.clear();
    discs_.clear();
    hasPick_ = false;
    if (r.display) {
        std::vector<Vec3> pts;
        pts.reserve(r.display->vertices.size());
        for (const SurfaceSample& s : r.display->vertices) pts.push_back(s.geom.p);
        addCurves(sectionTriangles(pts, r.display->triangles, plane), surface_, nullptr);
    }
    if (r.axis) {
        addCurves(sectionTriangles(r.axis->inner.points, r.axis->inner.triangles, plane), inner_, nullptr);
        addCurves(sectionTriangles(r.axis->outer.points, r.axis->outer.triangles, plane), outer_, &style);
    }
    if (r.foot && r.spheres) {
        SliceDiscOptions o;
        o.maxCount = discCount;
        band_ = defaultSliceBand(*r.foot);
        o.band = band_;
        for (const SliceDisc& d : sliceDiscs(*r.foot, *r.spheres, plane, o)) discs_.push_back(toDisc(d));
        if (pickedVertex >= 0) {
            const SliceDisc d = sliceDiscAt(*r.foot, *r.spheres, plane, pickedVertex);
            hasPick_ = d.footVertex >= 0;
            pick_ = toDisc(d);
            pickDistance_ = std::abs(plane.distance(d.foot));
        }
    }
    lo_ = glm::vec2(1e30f);
    hi_ = glm::vec2(-1e30f);
    for (const Curve& c : surface_)
        for (const glm::vec2& p : c.points) lo_ = glm::min(lo_, p), hi_ = glm::max(hi_, p);
    cutMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<Vertex> SliceView::lines3d() const {
    std::vector<Vertex> out;
    if (!computed_) return out;
    // The clipping plane keeps the side opposite to the slice plane's normal (Explorer::slicePlane).
    const Vec3 nudge = -1e-4 * diameter_ * key_.normal.normalized();
    auto world = [&](const glm::vec2& p) { return toGlm(origin_ + double(p.x) * u_ + double(p.y) * v_ + nudge); };
    auto segment = [&](const glm::vec2& a, const glm::vec2& b, const glm::vec4& c) {
        Vertex va, vb;
        va.pos = world(a), vb.pos = world(b);
        va.color = vb.color = c;
        out.push_back(va);
        out.push_back(vb);
    };
    auto curves = [&](const std::vector<Curve>& cs, const glm::vec4& c) {
        for (const Curve& k : cs) {
            for (std::size_t i = 1; i < k.points.size(); ++i) segment(k.points[i - 1], k.points[i], c);
            if (k.closed && k.points.size() > 2) segment(k.points.back(), k.points.front(), c);
        }
    };
    auto circle = [&](const glm::vec2& centre, float r, const glm::vec4& c) {
        constexpr int kSegments = 48;
        for (int i = 0; i < kSegments; ++i) {
            const float a0 = float(2 * M_PI * i / kSegments), a1 = float(2 * M_PI * (i + 1) / kSegments);
            segment(centre + r * glm::vec2(std::cos(a0), std::sin(a0)), centre + r * glm::vec2(std::cos(a1), std::sin(a1)), c);
        }
    };
    const glm::vec4 inner(innerColour_, 1.0f), outer(outerColour_, 1.0f);
    const glm::vec4 innerPale(glm::mix(innerColour_, glm::vec3(1.0f), 0.45f), 1.0f),
        outerPale(glm::mix(outerColour_, glm::vec3(1.0f), 0.45f), 1.0f);
    curves(surface_, glm::vec4(0.12f, 0.12f, 0.14f, 1.0f));
    curves(inner_, inner);
    curves(outer_, outer);
    for (const Disc& d : discs_) {
        if (innerDiscs && d.hasInner) circle(d.innerCentre, d.innerRadius, innerPale);
        if (outerDiscs && d.hasOuter) circle(d.outerCentre, d.outerRadius, outerPale);
    }
    if (hasPick_) {
        if (pick_.hasInner) circle(pick_.innerCentre, pick_.innerRadius, inner);
        if (pick_.hasOuter) circle(pick_.outerCentre, pick_.outerRadius, outer);
    }
    return out;
}

void SliceView::panelToggle() {
    ImGui::Checkbox("slice view (2D)", &open);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("the clipping plane's section: surface, inner and outer MA curves, medial discs");
}

void SliceView::panelSettings() {
    if (!open) return;
    ImGui::Indent();
    ImGui::SliderInt("slice discs", &discCount, 0, 100, "%d", ImGuiSliderFlags_AlwaysClamp);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("foot points near the plane whose spheres are drawn as discs");
    ImGui::Checkbox("inner discs", &innerDiscs);
    ImGui::SameLine();
    ImGui::Checkbox("outer discs", &outerDiscs);
    ImGui::Unindent();
}

void SliceView::draw(int w, int h, const SliceStyle& style) {
    if (!open) return;
    const float sw = float(width(w, h));
    ImGui::SetNextWindowPos(ImVec2(float(w) - sw - 8.0f, 8.0f), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(sw, float(h) - 16.0f), ImGuiCond_Always);
    ImGui::SetNextWindowBgAlpha(1.0f);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                   ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse;
    if (!ImGui::Begin("Slice view###slice", &open, flags)) {
        ImGui::End();
        return;
    }
    textLine("plane " + style.planeLabel);
    textLine(format("curves: %zu surface, %zu inner MA, %zu outer MA", surface_.size(), inner_.size(), outer_.size()));
    const double d = style.diameter > 0 ? style.diameter : 1.0;
    std::string discLine = format("%zu discs, feet within %.2g D", discs_.size(), band_ / d);
    if (hasPick_) discLine += format("; picked foot %.2g D off", pickDistance_ / d);
    textLine(discLine);
    if (ImGui::Button("Export SVG")) exportRequested = true;
    ImGui::SameLine();
    if (style.hideTimings)
        ImGui::TextDisabled("wheel: zoom, drag: pan, double click: fit");
    else
        ImGui::TextDisabled("cut in %.1f ms; wheel: zoom, drag: pan", cutMs_);
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const glm::vec2 size(std::max(avail.x, 16.0f), std::max(avail.y, 16.0f + kLegendHeight));
    ImGui::InvisibleButton("##figure", ImVec2(size.x, size.y));
    // Wheel zooms, drag pans, a double click frames the section again.
    if (ImGui::IsItemHovered()) {
        const float wheel = ImGui::GetIO().MouseWheel;
        if (wheel != 0) zoom_ = std::clamp(zoom_ * std::pow(1.15f, wheel), 0.1f, 200.0f);
        if (ImGui::IsMouseDoubleClicked(0)) zoom_ = 1.0f, pan_ = glm::vec2(0.0f);
    }
    if (ImGui::IsItemActive() && ImGui::IsMouseDragging(0, 1.0f)) {
        const ImVec2 d = ImGui::GetIO().MouseDelta;
        pan_ += glm::vec2(d.x, d.y);
    }
    drawFigure(glm::vec2(p0.x, p0.y), size, style);
    ImGui::End();
}

void SliceView::drawFigure(const glm::vec2& p0, const glm::vec2& size, const SliceStyle& style) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const glm::vec2 p1 = p0 + size;
    const glm::vec2 figHi(p1.x, p1.y - kLegendHeight);  // the figure above the legend
    dl->AddRectFilled(ImVec2(p0.x, p0.y), ImVec2(p1.x, p1.y), IM_COL32(255, 255, 255, 255));
    const ImU32 ink = colour(kSurfaceColour);
    if (surface_.empty()) {
        dl->AddText(ImVec2(p0.x + 12, p0.y + 12), ink, computed_ ? "the plane misses the surface" : "no result yet");
        return;
    }
    // Equal axis scale: the surface curves' box fills 88% of the figure's tighter side.
    const glm::vec2 ext = glm::max(hi_ - lo_, glm::vec2(1e-12f)), figSize = figHi - p0;
    const float scale = zoom_ * 0.88f * std::min(figSize.x / ext.x, figSize.y / ext.y);
    const glm::vec2 mid = 0.5f * (lo_ + hi_), centre = p0 + 0.5f * figSize + pan_;
    auto screen = [&](const glm::vec2& q) {
        return ImVec2(centre.x + (q.x - mid.x) * scale, centre.y - (q.y - mid.y) * scale);
    };
    dl->PushClipRect(ImVec2(p0.x, p0.y), ImVec2(figHi.x, figHi.y), true);
    std::vector<ImVec2> pts;
    auto curves = [&](const std::vector<Curve>& cs, ImU32 c, float thickness) {
        for (const Curve& k : cs) {
            pts.clear();
            for (const glm::vec2& q : k.points) pts.push_back(screen(q));
            dl->AddPolyline(pts.data(), int(pts.size()), c, k.closed ? ImDrawFlags_Closed : ImDrawFlags_None, thickness);
        }
    };
    auto circle = [&](const glm::vec2& c, float r, ImU32 col, float thickness) {
        const float rp = r * scale;
        if (rp < 0.5f || rp > 1e5f) return;
        dl->AddCircle(screen(c), rp, col, std::clamp(int(rp), 24, 256), thickness);
    };
    // Discs first (thin, translucent), the curves over them, the feet on top.
    for (const Disc& d : discs_) {
        if (innerDiscs && d.hasInner) circle(d.innerCentre, d.innerRadius, colour(style.inner, 0.45f), 1.0f);
        if (outerDiscs && d.hasOuter) circle(d.outerCentre, d.outerRadius, colour(style.outer, 0.45f), 1.0f);
    }
    curves(outer_, colour(style.outer), 2.0f);
    curves(inner_, colour(style.inner), 2.0f);
    curves(surface_, ink, 2.0f);
    for (const Disc& d : discs_)
        if ((innerDiscs && d.hasInner) || (outerDiscs && d.hasOuter)) dl->AddCircleFilled(screen(d.foot), 2.5f, ink);
    if (hasPick_) {
        if (pick_.hasInner) {
            circle(pick_.innerCentre, pick_.innerRadius, colour(style.inner), 3.0f);
            dl->AddCircleFilled(screen(pick_.innerCentre), 4.0f, colour(style.inner));
        }
        if (pick_.hasOuter) {
            circle(pick_.outerCentre, pick_.outerRadius, colour(style.outer), 3.0f);
            dl->AddCircleFilled(screen(pick_.outerCentre), 4.0f, colour(style.outer));
        }
        // Off the plane (beyond the discs' band) the foot's projection is only a ring.
        if (pickDistance_ <= band_) dl->AddCircleFilled(screen(pick_.foot), 5.0f, colour(kPickColour));
        dl->AddCircle(screen(pick_.foot), 5.0f, pickDistance_ <= band_ ? ink : colour(kPickColour), 12, 2.0f);
    }
    // Scale bar, top left: a round multiple of D near a fifth of the figure's width.
    if (style.diameter > 0) {
        const double len = niceBelow(0.2 * figSize.x / scale / style.diameter);
        const float px = float(len * style.diameter) * scale;
        const ImVec2 a(p0.x + 14, p0.y + 22), b(a.x + px, a.y);
        dl->AddLine(a, b, ink, 2.0f);
        dl->AddLine(ImVec2(a.x, a.y - 5), ImVec2(a.x, a.y + 5), ink, 2.0f);
        dl->AddLine(ImVec2(b.x, b.y - 5), ImVec2(b.x, b.y + 5), ink, 2.0f);
        char label[32];
        std::snprintf(label, sizeof label, "%g D", len);
        dl->AddText(ImVec2(b.x + 8, a.y - 7), ink, label);
    }
    dl->PopClipRect();

    // Legend: two rows of three entries under the figure.
    dl->AddLine(ImVec2(p0.x, figHi.y), ImVec2(p1.x, figHi.y), IM_COL32(200, 200, 200, 255), 1.0f);
    struct Entry {
        const char* label;
        ImU32 c;
        float thickness;
        bool circle;
    };
    const Entry entries[] = {
        {"surface", ink, 2.0f, false},
        {"inner MA", colour(style.inner), 2.0f, false},
        {"outer MA", colour(style.outer), 2.0f, false},
        {"inner discs", colour(style.inner, 0.6f), 1.0f, true},
        {"outer discs", colour(style.outer, 0.6f), 1.0f, true},
        {"picked foot", colour(kPickColour), 0.0f, true},
    };
    const float col = size.x / 3.0f;
    for (int i = 0; i < 6; ++i) {
        const Entry& e = entries[i];
        const ImVec2 at(p0.x + 10 + col * float(i % 3), figHi.y + 8 + 19 * float(i / 3));
        const ImVec2 mid(at.x + 11, at.y + 7);
        if (!e.circle)
            dl->AddLine(ImVec2(at.x, mid.y), ImVec2(at.x + 22, mid.y), e.c, e.thickness);
        else if (e.thickness > 0)
            dl->AddCircle(mid, 6.0f, e.c, 16, 1.5f);
        else
            dl->AddCircleFilled(mid, 5.0f, e.c);
        dl->AddText(ImVec2(at.x + 28, at.y), ink, e.label);
    }
}

std::string SliceView::svgText(const SliceStyle& style) const {
    if (surface_.empty()) throw std::runtime_error("the plane misses the surface: no slice to export");
    std::ostringstream f;
    // y up in the plane is y down in SVG: every point is written as (x, -y).
    const glm::vec2 ext = hi_ - lo_, pad = 0.06f * glm::vec2(std::max(ext.x, ext.y));
    const float stroke = 0.004f * std::max(ext.x, ext.y);
    auto hex = [](const glm::vec3& c) {
        char b[8];
        std::snprintf(b, sizeof b, "#%02x%02x%02x", int(std::lround(c.r * 255)), int(std::lround(c.g * 255)),
                      int(std::lround(c.b * 255)));
        return std::string(b);
    };
    // Under the figure a band for the legend (two rows of three entries, as in the window) and
    // the scale bar: a figure without them was of no known size or meaning. Their text is set in
    // output pixels (a group scaled by PX, world units per pixel of the 800-pixel-wide picture):
    // fonts a few hundredths of a unit high render badly.
    const float fullW = ext.x + 2 * pad.x, px = std::max(fullW, 1e-12f) / 800.0f, band = 70.0f * px;
    const float top = -hi_.y - pad.y, figH = ext.y + 2 * pad.y, fullH = figH + band;
    f << "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"" << lo_.x - pad.x << ' ' << top << ' ' << fullW << ' '
      << fullH << "\" width=\"800\" height=\"" << int(std::lround(fullH / px)) << "\">\n"
      << "<!-- medialoop-explorer slice view: plane " << style.planeLabel << "; D = " << style.diameter << " -->\n"
      << "<rect x=\"" << lo_.x - pad.x << "\" y=\"" << top << "\" width=\"" << fullW << "\" height=\"" << fullH
      << "\" fill=\"white\"/>\n";
    {
        f << "<g id=\"legend\" transform=\"translate(" << lo_.x - pad.x << ' ' << top + figH << ") scale(" << px
          << ")\" font-family=\"sans-serif\" font-size=\"13\" fill=\"#141414\">\n"
          << "<line x1=\"0\" y1=\"0\" x2=\"800\" y2=\"0\" stroke=\"#c8c8c8\" stroke-width=\"1\"/>\n";
        struct Entry {
            const char* label;
            glm::vec3 c;
            int kind;  // 0 line, 1 ring, 2 dot
        };
        const Entry entries[] = {{"limit surface", kSurfaceColour, 0}, {"inner MA", style.inner, 0},
                                 {"outer MA", style.outer, 0},         {"inner discs", style.inner, 1},
                                 {"outer discs", style.outer, 1},      {"picked foot point", kPickColour, 2}};
        for (int i = 0; i < 6; ++i) {
            const Entry& e = entries[i];
            const int ax = 16 + 262 * (i % 3), ay = 22 + 26 * (i / 3);
            if (e.kind == 0)
                f << "<line x1=\"" << ax << "\" y1=\"" << ay << "\" x2=\"" << ax + 32 << "\" y2=\"" << ay
                  << "\" stroke=\"" << hex(e.c) << "\" stroke-width=\"3\"/>\n";
            else
                f << "<circle cx=\"" << ax + 16 << "\" cy=\"" << ay << "\" r=\"7\" fill=\""
                  << (e.kind == 2 ? hex(e.c) : "none") << "\" stroke=\"" << hex(e.c) << "\" stroke-width=\"1.5\"/>\n";
            f << "<text x=\"" << ax + 42 << "\" y=\"" << ay + 5 << "\">" << e.label << "</text>\n";
        }
        f << "</g>\n";
    }
    if (style.diameter > 0) {
        // A round multiple of D near a fifth of the figure's width, at its top left.
        const double len = niceBelow(0.2 * double(fullW) / style.diameter);
        const float barW = float(len * style.diameter), ax = lo_.x - pad.x + 16 * px, ay = top + 22 * px;
        char label[32];
        std::snprintf(label, sizeof label, "%g D", len);
        f << "<g id=\"scale-bar\" stroke=\"#141414\" stroke-width=\"" << 2 * px << "\">\n"
          << "<line x1=\"" << ax << "\" y1=\"" << ay << "\" x2=\"" << ax + barW << "\" y2=\"" << ay << "\"/>\n"
          << "<line x1=\"" << ax << "\" y1=\"" << ay - 5 * px << "\" x2=\"" << ax << "\" y2=\"" << ay + 5 * px << "\"/>\n"
          << "<line x1=\"" << ax + barW << "\" y1=\"" << ay - 5 * px << "\" x2=\"" << ax + barW << "\" y2=\""
          << ay + 5 * px << "\"/>\n"
          << "<text transform=\"translate(" << ax + barW + 8 * px << ' ' << ay + 5 * px << ") scale(" << px
          << ")\" stroke=\"none\" fill=\"#141414\" font-family=\"sans-serif\" font-size=\"13\">" << label
          << "</text>\n</g>\n";
    }
    auto circle = [&](const glm::vec2& c, float r, const glm::vec3& col, float width, float alpha) {
        f << "<circle cx=\"" << c.x << "\" cy=\"" << -c.y << "\" r=\"" << r << "\" fill=\"none\" stroke=\"" << hex(col)
          << "\" stroke-opacity=\"" << alpha << "\" stroke-width=\"" << width << "\"/>\n";
    };
    auto curves = [&](const std::vector<Curve>& cs, const glm::vec3& col, const char* id) {
        f << "<g id=\"" << id << "\" fill=\"none\" stroke=\"" << hex(col) << "\" stroke-width=\"" << 2 * stroke
          << "\" stroke-linejoin=\"round\">\n";
        for (const Curve& c : cs) {
            f << (c.closed ? "<polygon" : "<polyline") << " points=\"";
            for (const glm::vec2& p : c.points) f << p.x << ',' << -p.y << ' ';
            f << "\"/>\n";
        }
        f << "</g>\n";
    };
    for (const Disc& d : discs_) {
        if (innerDiscs && d.hasInner) circle(d.innerCentre, d.innerRadius, style.inner, stroke, 0.5f);
        if (outerDiscs && d.hasOuter) circle(d.outerCentre, d.outerRadius, style.outer, stroke, 0.5f);
    }
    curves(outer_, style.outer, "outer-ma");
    curves(inner_, style.inner, "inner-ma");
    curves(surface_, kSurfaceColour, "surface");
    if (hasPick_) {
        if (pick_.hasInner) circle(pick_.innerCentre, pick_.innerRadius, style.inner, 3 * stroke, 1.0f);
        if (pick_.hasOuter) circle(pick_.outerCentre, pick_.outerRadius, style.outer, 3 * stroke, 1.0f);
        circle(pick_.foot, 2 * stroke, kPickColour, 2 * stroke, 1.0f);
    }
    f << "</svg>\n";
    return f.str();
}

void SliceView::writeSvg(const std::string& path, const SliceStyle& style) const {
    medialoop::writeTextFile(path, svgText(style));
}

}  // namespace explorer
