// "surface": the limit surface as the display tessellation the worker computed
// (PipelineResult::display), coloured uniformly, per patch, by extraordinary patches, or by
// lfs at its vertices (PipelineResult::displayLfs, viridis, with legend, range and log), or by
// lfs(exact) - lfs(Bfr) against the comparison run (LfsDifference.h, diverging map symmetric
// about 0), or by the per-patch tessellation rate of `medialoop rates --from min`
// (PipelineResult::rates, computed by the worker while this colouring is shown; viridis over
// log2 of the rate, with legend), or by a curvature of the limit surface
// (PipelineResult::displayCurvature, core's SurfaceCurvature.h from the evaluator's derivatives;
// CurvatureMap.h: diverging map, symmetric range, optional signed log), or as zebra stripes or
// isophotes (shaders/mesh.frag, from the per-fragment normal), or by which MA soup sets lfs at
// each display vertex (PipelineResult::displayLfsSide: inner red, outer blue, in the MA layers'
// colours, with the two counts). Aliases "patches", "ev-patches", "lfs", "lfs-diff", "rates",
// "curvature-gaussian", "curvature-mean", "curvature-min", "curvature-max", "zebra",
// "isophotes" and "lfs-source" switch it on in that colouring.
#include "layers/Layer.h"
#include "PanelText.h"

#include "ColourBar.h"
#include "Colormap.h"
#include "CurvatureMap.h"
#include "LfsDifference.h"
#include "layers/Scene.h"

#include "medialoop/mesh/MeshIO.h"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <unordered_map>

namespace explorer {

using namespace medialoop;

namespace {

// In the panel combo's order.
enum class Coloring {
    Uniform, Patches, Extraordinary, Lfs, LfsDiff, Rates,
    CurvatureGaussian, CurvatureMean, CurvatureMin, CurvatureMax, Zebra, Isophotes, LfsSource
};
// The --layers aliases, by Coloring (Uniform is the layer's own key).
const char* const kAliases[] = {"surface", "patches", "ev-patches", "lfs", "lfs-diff", "rates",
                                "curvature-gaussian", "curvature-mean", "curvature-min", "curvature-max",
                                "zebra", "isophotes", "lfs-source"};
constexpr int kColorings = int(sizeof kAliases / sizeof kAliases[0]);

bool isCurvature(Coloring c) { return c >= Coloring::CurvatureGaussian && c <= Coloring::CurvatureMax; }
CurvatureKind curvatureKind(Coloring c) { return CurvatureKind(int(c) - int(Coloring::CurvatureGaussian)); }

class SurfaceLayer final : public Layer {
public:
    using Layer::Layer;

    std::vector<std::string> aliases() const override { return {std::begin(kAliases) + 1, std::end(kAliases)}; }
    void applyAlias(const std::string& name) override {
        for (int c = 0; c < kColorings; ++c)
            if (name == kAliases[c]) setColoring(Coloring(c));
    }
    bool wantsComparison() const override { return coloring_ == Coloring::LfsDiff; }
    bool wantsRates() const override { return coloring_ == Coloring::Rates; }

    void copyChoices(const Layer& other) override {
        const auto* o = dynamic_cast<const SurfaceLayer*>(&other);
        if (!o) return;
        stripes_ = o->stripes_;
        if (coloring_ != o->coloring_) setColoring(o->coloring_);
    }

    void shareRanges(const Layer& other) override {
        const auto* o = dynamic_cast<const SurfaceLayer*>(&other);
        if (!o) return;
        // lfs is drawn from the range in the shader: the other half's range, for equal colours.
        lfsLog_ = o->lfsLog_;
        lfsMin_ = o->lfsMin_, lfsMax_ = o->lfsMax_;
        const bool recolour = curvRange_ != o->curvRange_ || curvLog_ != o->curvLog_ || diffRange_ != o->diffRange_;
        curvRange_ = o->curvRange_, curvLog_ = o->curvLog_, diffRange_ = o->diffRange_;
        if (recolour) uploadColors();
    }

    std::vector<Legend> legends() const override {
        Legend l;
        if (coloring_ == Coloring::Lfs && hasLfs_) {
            // In units of D, as every other length the explorer shows.
            const float D = float(diameter_ > 0 ? diameter_ : 1.0);
            auto value = [&](float t) {
                return lfsLog_ ? std::exp(std::log(lfsMin_) + t * (std::log(lfsMax_) - std::log(lfsMin_)))
                               : lfsMin_ + t * (lfsMax_ - lfsMin_);
            };
            l.title = lfsLog_ ? "lfs (log)" : "lfs";
            l.units = "D";
            l.map = viridis;
            l.lo = number("%.3g", value(0.0f) / D), l.mid = number("%.3g", value(0.5f) / D),
            l.hi = number("%.3g", value(1.0f) / D);
        } else if (coloring_ == Coloring::LfsDiff) {
            l.title = "lfs(" + diff_.minuend + ") - lfs(" + diff_.subtrahend + ")";
            l.units = "D";
            if (diff_.perVertex.empty()) l.note = diff_.why;
            l.map = [](float t) { return diverging(2.0f * t - 1.0f); };
            l.lo = number("%.2e", -diffRange_), l.mid = "0", l.hi = number("%.2e", diffRange_);
        } else if (coloring_ == Coloring::Rates) {
            l.title = "Bfr inner rate per patch (log2)";
            if (patchRate_.empty()) l.note = "tessellation rates: computing...";
            l.map = viridis;
            const double mid = std::exp2(0.5 * (std::log2(double(rateMin_)) + std::log2(double(rateMax_))));
            l.lo = std::to_string(rateMin_), l.mid = number("%.0f", float(mid)), l.hi = std::to_string(rateMax_);
        } else if (isCurvature(coloring_)) {
            l.title = curvatureLabel(curvatureKind(coloring_));
            if (curvLog_) l.title += " (signed log)";
            if (curv_.perVertex.empty()) l.note = "no display tessellation yet";
            l.map = [](float t) { return diverging(2.0f * t - 1.0f); };
            l.lo = number("%.3g", curvatureAtFraction(-1.0f, curvRange_, curvLog_));
            l.mid = number("%.3g", curvatureAtFraction(0.0f, curvRange_, curvLog_));
            l.hi = number("%.3g", curvatureAtFraction(1.0f, curvRange_, curvLog_));
        } else if (coloring_ == Coloring::LfsSource) {
            l.title = "lfs set by";
            l.swatches = {{sideColor_[0], "inner MA"}, {sideColor_[1], "outer MA"}};
        } else {
            return {};
        }
        return {l};
    }

    void build(const PipelineResult& r, const Scene& scene) override {
        const PipelineResult* other = scene.comparison();
        const auto otherLfs = other ? other->displayLfs : nullptr;
        const bool diffChanged = otherLfs != otherLfs_ || r.displayLfs != lfs_ || r.display != display_ ||
                                 other != otherRun_ || scene.comparisonWhy != otherWhy_;
        otherLfs_ = otherLfs;
        otherRun_ = other;
        otherWhy_ = scene.comparisonWhy;
        if (diffChanged) {
            // Both halves of a side-by-side view show the one difference lfs(A) - lfs(B) (or
            // exact - Bfr), each on its own run's display tessellation (they list the same
            // vertices): one legend, the same colours for the same values.
            diff_ = scene.isRunB() && other ? lfsDifference(*other, &r) : lfsDifference(r, other);
            if (!other && !scene.comparisonWhy.empty()) diff_.why = scene.comparisonWhy;
            diffRange_ = defaultDiffRange(diff_);
        }
        const bool geomChanged = r.display != display_ || r.surface != surface_;
        const bool lfsChanged = geomChanged || r.displayLfs != lfs_;
        // A new run on the same control mesh keeps the user's lfs range.
        const bool keepRange = hasLfs_ && r.mesh == mesh_;
        const float keepMin = lfsMin_, keepMax = lfsMax_;
        display_ = r.display;
        surface_ = r.surface;
        lfs_ = r.displayLfs;
        mesh_ = r.mesh;
        if (geomChanged) buildGeometry();
        if (lfsChanged) {
            buildLfs();
            if (keepRange && hasLfs_) lfsMin_ = keepMin, lfsMax_ = keepMax;
        }
        const bool ratesChanged = geomChanged || r.rates != rates_;
        rates_ = r.rates;
        if (ratesChanged) buildRates();
        const bool sideChanged = geomChanged || r.displayLfsSide != lfsSide_;
        lfsSide_ = r.displayLfsSide;
        if (sideChanged) countSides();
        for (int side = 0; side < 2; ++side)
            if (const Layer* ma = scene.find(side == 0 ? "ma-inner" : "ma-outer")) sideColor_[side] = ma->color;
        const bool curvatureChanged = geomChanged || r.displayCurvature != curvature_;
        curvature_ = r.displayCurvature;
        diameter_ = r.mesh ? r.mesh->stats.diameter : 1.0;
        if (curvatureChanged) buildCurvature();
        if (lfsChanged || diffChanged || ratesChanged || curvatureChanged || sideChanged) uploadColors();
    }

    bool bounds(glm::vec3& lo, glm::vec3& hi) const override {
        if (!available) return false;
        lo = lo_;
        hi = hi_;
        return true;
    }

    void draw(DrawPass pass, DrawContext& ctx, const Scene&) const override {
        if (pass != DrawPass::Surfaces) return;
        MeshStyle s;
        s.colorMode = coloring_ == Coloring::Lfs && hasLfs_ ? 2
                      : coloring_ == Coloring::Zebra     ? 3
                      : coloring_ == Coloring::Isophotes ? 4
                      : coloring_ == Coloring::Uniform   ? 0
                                                         : 1;
        s.stripes = float(stripes_);
        s.scalarMin = lfsMin_;
        s.scalarMax = lfsMax_;
        s.scalarLog = lfsLog_;
        // The eps-sampled mesh lies on this surface at its corners and within a sag inside it:
        // at the Surfaces pass's common offset the two z-fought in grey speckles. The limit
        // surface, the base the other layers sit on, is pushed farther back.
        glPolygonOffset(3.0f, 8.0f);
        ctx.mesh(mesh3_, color, opacity, s);
        glPolygonOffset(1.0f, 1.0f);  // the Surfaces pass's offset (Renderer.cpp)
    }

    int exportObj(const std::string& prefix, const PipelineResult&) const override {
        if (!display_) return 0;
        const Tessellation& t = *display_;
        ObjWriteOptions o;
        const std::vector<Vec3> normals = t.normals();
        o.normals = &normals;
        std::vector<Vec3> colors;
        if (hasLfs_) {
            for (std::size_t i = 0; i < t.vertices.size(); ++i) {
                const float x = i < lfsPerVertex_.size() ? lfsPerVertex_[i] : 0.0f;
                const float s = lfsLog_ ? (std::log(std::max(x, 1e-30f)) - std::log(lfsMin_)) /
                                              (std::log(lfsMax_) - std::log(lfsMin_))
                                        : (x - lfsMin_) / (lfsMax_ - lfsMin_);
                const glm::vec3 c = viridis(s);
                colors.emplace_back(c.r, c.g, c.b);
            }
            o.colors = &colors;
        }
        o.header = "medialoop-explorer: limit surface, display level " + std::to_string(t.level) +
                   (hasLfs_ ? ", vertex colours = lfs (viridis)" : "");
        writeObj(prefix + "-surface.obj", t.mesh(), o);
        return 1;
    }

    bool hasOpacitySlider() const override { return true; }

    void panelSettings(PanelContext& ctx) override {
        int c = int(coloring_);
        const char* modes[] = {"uniform", "patch colours", "extraordinary patches", "lfs (viridis)",
                               "lfs A - B", "tessellation rate", "Gaussian curvature", "mean curvature",
                               "min principal curvature", "max principal curvature", "zebra (reflection lines)",
                               "isophotes", "lfs source (inner / outer MA)"};
        static_assert(sizeof modes / sizeof modes[0] == kColorings);
        if (ImGui::Combo("surface colour", &c, modes, kColorings)) setColoring(Coloring(c));
        int dl = ctx.displayLevel;
        ImGui::InputInt("display level", &dl, 1, 1);  // +/- one level (a slider jumped several)
        dl = std::clamp(dl, 2, 16);
        if (dl != ctx.displayLevel && ctx.setDisplayLevel) ctx.setDisplayLevel(dl);
        // The difference map and the rates have their own legends.
        if (hasLfs_ && (coloring_ == Coloring::Lfs || coloring_ == Coloring::Uniform || coloring_ == Coloring::Patches ||
                        coloring_ == Coloring::Extraordinary)) {
            ImGui::Checkbox("log lfs", &lfsLog_);
            ImGui::DragFloatRange2("lfs range", &lfsMin_, &lfsMax_, (lfsDataMax_ - lfsDataMin_) / 200.0f,
                                   lfsDataMin_ * 0.0f, lfsDataMax_ * 2.0f, "%.4g", nullptr, ImGuiSliderFlags_AlwaysClamp);
            lfsMin_ = std::max(lfsMin_, 1e-12f);
            lfsMax_ = std::max(lfsMax_, lfsMin_ * 1.0001f);
            if (ImGui::SmallButton("reset range")) {
                lfsMin_ = lfsDataMin_;
                lfsMax_ = lfsDataMax_;
            }
            legend();
        }
        if (coloring_ == Coloring::LfsDiff) diffPanel();
        if (coloring_ == Coloring::Rates) ratesPanel(ctx);
        if (isCurvature(coloring_)) curvaturePanel();
        if (coloring_ == Coloring::LfsSource) lfsSourcePanel();
        if (coloring_ == Coloring::Zebra || coloring_ == Coloring::Isophotes)
            ImGui::SliderInt("stripes", &stripes_, 2, 40, "%d", ImGuiSliderFlags_AlwaysClamp);
    }

    void panelStatistics(PanelContext&) override {
        textWrapped(format("display tessellation: %d triangles (level %d)", display_ ? int(display_->triangles.size()) : 0,
                    display_ ? display_->level : 0));
    }

private:
    void setColoring(Coloring c) {
        coloring_ = c;
        if (isCurvature(c)) buildCurvature();
        uploadColors();
    }

    // The shown curvature per display vertex, its default range (a new kind or new data resets
    // the user's range).
    void buildCurvature() {
        curv_ = CurvatureField{};
        if (!isCurvature(coloring_) || !curvature_ || !display_ || curvature_->size() != display_->vertices.size())
            return;
        curv_ = curvatureField(*curvature_, curvatureKind(coloring_), diameter_);
        curvRange_ = curv_.range;
    }

    void curvaturePanel() {
        if (curv_.perVertex.empty()) {
            ImGui::TextDisabled("curvature: none (no display tessellation yet)");
            return;
        }
        bool changed = ImGui::Checkbox("signed log", &curvLog_);
        changed |= ImGui::DragFloat("curvature range", &curvRange_, curvRange_ / 50.0f, 1e-9f, curv_.maxAbs * 2.0f, "%.3g", ImGuiSliderFlags_AlwaysClamp);
        curvRange_ = std::max(curvRange_, 1e-9f);
        if (ImGui::SmallButton("reset curvature range")) curvRange_ = curv_.range, changed = true;
        if (changed) uploadColors();
        colourBar([](float t) { return diverging(2.0f * t - 1.0f); },
                  number("%.3g", curvatureAtFraction(-1.0f, curvRange_, curvLog_)),
                  number("%.3g", curvatureAtFraction(0.0f, curvRange_, curvLog_)),
                  number("%.3g", curvatureAtFraction(1.0f, curvRange_, curvLog_)));
        textWrapped(format("%s (D = %.3g): red positive (%d vertices), blue negative (%d), grey undefined (%d); "
                           "max |value| %.3g",
                           curvatureLabel(curvatureKind(coloring_)), diameter_, curv_.positive, curv_.negative,
                           curv_.undefined, double(curv_.maxAbs)));
    }

    void buildGeometry() {
        mesh3_.clear();
        cpu_.clear();
        available = false;
        if (!display_ || !surface_) return;
        const Tessellation& t = *display_;
        lo_ = glm::vec3(std::numeric_limits<float>::max());
        hi_ = glm::vec3(-std::numeric_limits<float>::max());
        for (const auto& s : t.vertices) {
            lo_ = glm::min(lo_, toGlm(s.geom.p));
            hi_ = glm::max(hi_, toGlm(s.geom.p));
        }
        const std::vector<Vec3> normals = t.normals();
        const int np = surface_->numPatches();
        patchTouches_.assign(std::size_t(np), false);
        patchCornerEv_.assign(std::size_t(np), {false, false, false});
        patchCornerColor_.assign(std::size_t(np), {});
        for (int k = 0; k < np; ++k) {
            const PatchInfo& info = surface_->patch(k);
            patchTouches_[std::size_t(k)] = info.touchesExtraordinary();
            for (std::size_t j = 0; j < 3; ++j) {
                patchCornerEv_[std::size_t(k)][j] = info.cornerExtraordinary[j];
                patchCornerColor_[std::size_t(k)][j] = valenceColor(info.cornerValence[j]);
            }
        }
        // Per-patch local index of each global vertex, for the (u, v) in the triangle's own
        // patch (a vertex on a shared edge was evaluated by the lower-index patch).
        std::vector<std::unordered_map<int, int>> local(t.patchVertexIds.size());
        for (std::size_t k = 0; k < t.patchVertexIds.size(); ++k)
            for (std::size_t j = 0; j < t.patchVertexIds[k].size(); ++j) local[k][t.patchVertexIds[k][j]] = int(j);
        cpu_.resize(t.triangles.size() * 3);
        uvw_.resize(t.triangles.size() * 3);
        triPatch_.resize(t.triangles.size());
        globalVertex_.resize(t.triangles.size() * 3);
        for (std::size_t ti = 0; ti < t.triangles.size(); ++ti) {
            const int k = ti < t.trianglePatch.size() ? t.trianglePatch[ti] : 0;
            triPatch_[ti] = k;
            for (std::size_t c = 0; c < 3; ++c) {
                const int g = t.triangles[ti][c];
                Vertex& v = cpu_[ti * 3 + c];
                v.pos = toGlm(t.vertices[std::size_t(g)].geom.p);
                v.normal = toGlm(normals[std::size_t(g)]);
                globalVertex_[ti * 3 + c] = g;
                glm::vec3 uvw(1.0f / 3.0f);
                if (std::size_t(k) < local.size()) {
                    auto it = local[std::size_t(k)].find(g);
                    if (it != local[std::size_t(k)].end()) {
                        const Vec2& uv = t.patchUV[std::size_t(k)][std::size_t(it->second)];
                        uvw = glm::vec3(float(1 - uv.x() - uv.y()), float(uv.x()), float(uv.y()));
                    }
                }
                uvw_[ti * 3 + c] = uvw;
            }
        }
        available = true;
    }

    void buildLfs() {
        lfsPerVertex_.clear();
        hasLfs_ = false;
        if (!lfs_ || !display_ || lfs_->size() != display_->vertices.size()) return;
        lfsPerVertex_.assign(lfs_->begin(), lfs_->end());
        float mn = std::numeric_limits<float>::max(), mx = -std::numeric_limits<float>::max();
        for (float x : lfsPerVertex_)
            if (std::isfinite(x) && x > 0) mn = std::min(mn, x), mx = std::max(mx, x);
        if (mn > mx) return;
        lfsDataMin_ = mn;
        lfsDataMax_ = mx;
        if (lfsDataMax_ <= lfsDataMin_) lfsDataMax_ = lfsDataMin_ * 1.001f + 1e-9f;
        lfsMin_ = lfsDataMin_;
        lfsMax_ = lfsDataMax_;
        hasLfs_ = true;
    }

    void uploadColors() {
        if (cpu_.empty()) return;
        const glm::vec3 base = color;
        for (std::size_t i = 0; i < cpu_.size(); ++i) {
            Vertex& v = cpu_[i];
            const int k = triPatch_[i / 3];
            switch (coloring_) {
                case Coloring::Uniform: v.color = glm::vec4(base, 1.0f); break;
                case Coloring::Patches: v.color = glm::vec4(categorical(k), 1.0f); break;
                case Coloring::Extraordinary: {
                    glm::vec3 c = base * 0.85f;
                    if (k < int(patchTouches_.size()) && patchTouches_[std::size_t(k)]) {
                        c = glm::vec3(0.95f, 0.78f, 0.45f);
                        const glm::vec3 w = uvw_[i];
                        for (int j = 0; j < 3; ++j)
                            if (patchCornerEv_[std::size_t(k)][std::size_t(j)]) {
                                const float a = std::pow(std::clamp(w[j], 0.0f, 1.0f), 2.0f);
                                c = glm::mix(c, patchCornerColor_[std::size_t(k)][std::size_t(j)], a);
                            }
                    }
                    v.color = glm::vec4(c, 1.0f);
                    break;
                }
                case Coloring::Lfs: v.color = glm::vec4(base, 1.0f); break;
                case Coloring::Rates:
                    v.color = patchRate_.empty() || std::size_t(k) >= patchRate_.size()
                                  ? glm::vec4(base * 0.6f, 1.0f)
                                  : glm::vec4(viridis(rateFraction(patchRate_[std::size_t(k)])), 1.0f);
                    break;
                case Coloring::CurvatureGaussian:
                case Coloring::CurvatureMean:
                case Coloring::CurvatureMin:
                case Coloring::CurvatureMax: {
                    const std::size_t g = std::size_t(globalVertex_[i]);
                    v.color = g >= curv_.perVertex.size() || !curv_.valid[g]
                                  ? glm::vec4(base * 0.6f, 1.0f)
                                  : glm::vec4(diverging(curvatureFraction(curv_.perVertex[g], curvRange_, curvLog_)), 1.0f);
                    break;
                }
                case Coloring::Zebra:
                case Coloring::Isophotes: v.color = glm::vec4(base, 1.0f); break;
                case Coloring::LfsSource: {
                    const std::size_t g = std::size_t(globalVertex_[i]);
                    v.color = !hasSides() ? glm::vec4(base * 0.6f, 1.0f)
                              : glm::vec4(sideColor_[(*lfsSide_)[g] == LfsSide::Inner ? 0 : 1], 1.0f);
                    break;
                }
                case Coloring::LfsDiff: {
                    const int g = globalVertex_[i];
                    v.color = diff_.perVertex.empty() ? glm::vec4(base * 0.6f, 1.0f)
                                                      : glm::vec4(diverging(diff_.perVertex[std::size_t(g)] / diffRange_), 1.0f);
                    break;
                }
            }
            const int g = globalVertex_[i];
            v.scalar = g < int(lfsPerVertex_.size()) ? lfsPerVertex_[std::size_t(g)] : 0.0f;
        }
        mesh3_.upload(cpu_, GL_TRIANGLES);
    }

    // The patches' inner rates (of a run of the same limit surface) and their range.
    void buildRates() {
        patchRate_.clear();
        if (!rates_ || !surface_ || rates_->patches.size() != std::size_t(surface_->numPatches())) return;
        rateMin_ = std::numeric_limits<int>::max();
        rateMax_ = 1;
        for (const PatchRateInfo& p : rates_->patches) {
            patchRate_.push_back(p.rate);
            rateMin_ = std::min(rateMin_, p.rate);
            rateMax_ = std::max(rateMax_, p.rate);
        }
    }

    // Position of RATE on the legend: log2, since the rates of one mesh span 1 to 256 and
    // the cost of a patch grows with the rate squared.
    float rateFraction(int rate) const {
        if (rateMax_ <= rateMin_) return 0.5f;
        return float((std::log2(double(rate)) - std::log2(double(rateMin_))) /
                     (std::log2(double(rateMax_)) - std::log2(double(rateMin_))));
    }

    void ratesPanel(const PanelContext& ctx) const {
        if (patchRate_.empty()) {
            const bool running = ctx.shown && ctx.shown->params.computeRates && !ctx.shown->finished;
            ImGui::TextDisabled("%s", running || !ctx.shown || !ctx.shown->params.computeRates
                                          ? "tessellation rates: computing..."
                                          : "tessellation rates: none (see the error above)");
            return;
        }
        const double mid = std::exp2(0.5 * (std::log2(double(rateMin_)) + std::log2(double(rateMax_))));
        colourBar(viridis, std::to_string(rateMin_), number("%.0f", float(mid)), std::to_string(rateMax_));
        const TessellationRates& r = *rates_;
        textWrapped(format("Bfr inner rate per patch at eps %.3g (from the minimum lfs, certified): %d..%d; "
                           "%ld facets certified, %ld unproven within delta, %ld failing at the rate cap",
                           r.eps, rateMin_, rateMax_, r.facetsCertified, r.facetsUnprovenWithinDelta,
                           r.facetsFailingAtRateCap));
    }

    bool hasSides() const { return lfsSide_ && display_ && lfsSide_->size() == display_->vertices.size(); }

    void countSides() {
        innerSide_ = outerSide_ = 0;
        if (!hasSides()) return;
        for (LfsSide s : *lfsSide_) (s == LfsSide::Inner ? innerSide_ : outerSide_)++;
    }

    // The two colours and how many display vertices each soup wins.
    void lfsSourcePanel() const {
        if (!hasSides()) {
            ImGui::TextDisabled("lfs source: none (no lfs at the display vertices yet)");
            return;
        }
        for (int side = 0; side < 2; ++side) {
            const glm::vec3& c = sideColor_[side];
            ImGui::ColorButton(side == 0 ? "##inner" : "##outer", ImVec4(c.r, c.g, c.b, 1.0f),
                               ImGuiColorEditFlags_NoTooltip | ImGuiColorEditFlags_NoPicker);
            ImGui::SameLine();
            const int n = side == 0 ? innerSide_ : outerSide_;
            const double share = 100.0 * n / std::max(1, innerSide_ + outerSide_);
            textWrapped(format("%s MA nearer: %d vertices (%.1f %%)", side == 0 ? "inner" : "outer", n, share));
        }
    }

    // The viridis bar with the range's ends and middle.
    void legend() const {
        auto value = [&](float t) {
            return lfsLog_ ? std::exp(std::log(lfsMin_) + t * (std::log(lfsMax_) - std::log(lfsMin_)))
                           : lfsMin_ + t * (lfsMax_ - lfsMin_);
        };
        colourBar(viridis, number("%.3g", value(0.0f)), number("%.3g", value(0.5f)), number("%.3g", value(1.0f)));
    }

    static std::string number(const char* format, float x) {
        char text[32];
        std::snprintf(text, sizeof text, format, double(x));
        return text;
    }

    // The diverging bar over [-range, range] (units of D) and what the map shows.
    void diffPanel() {
        if (diff_.perVertex.empty()) {
            ImGui::TextDisabled("lfs difference: %s", diff_.why.c_str());
            return;
        }
        if (ImGui::DragFloat("diff range", &diffRange_, diffRange_ / 50.0f, 1e-12f, diff_.maxAbs * 2.0f, "%.2e D", ImGuiSliderFlags_AlwaysClamp)) {
            diffRange_ = std::max(diffRange_, 1e-12f);
            uploadColors();
        }
        colourBar([](float t) { return diverging(2.0f * t - 1.0f); }, number("%.2e", -diffRange_), "0",
                  number("%.2e", diffRange_));
        const char *m = diff_.minuend.c_str(), *t = diff_.subtrahend.c_str();
        textWrapped(format("lfs(%s) - lfs(%s) in D (%s): red %s larger (%d vertices), blue smaller (%d); "
                           "max |diff| %.2e",
                           m, t, diff_.differ.c_str(), m, diff_.positive, diff_.negative, double(diff_.maxAbs)));
    }

    // The 98th percentile of the nonzero |differences|: a few spike vertices would otherwise
    // take the whole range and leave the rest of the map white.
    static float defaultDiffRange(const LfsDifference& d) {
        std::vector<float> mags;
        for (float x : d.perVertex)
            if (x != 0) mags.push_back(std::abs(x));
        if (mags.empty()) return 1e-6f;
        const std::size_t k = std::min(mags.size() - 1, std::size_t(0.98 * double(mags.size())));
        std::nth_element(mags.begin(), mags.begin() + std::ptrdiff_t(k), mags.end());
        return std::max(mags[k], 1e-12f);
    }

    Coloring coloring_ = Coloring::Uniform;
    std::shared_ptr<const std::vector<SurfaceCurvature>> curvature_;
    double diameter_ = 1.0;
    CurvatureField curv_;
    float curvRange_ = 1.0f;
    bool curvLog_ = false;
    int stripes_ = 8;  // zebra / isophote stripe pairs
    std::shared_ptr<const std::vector<LfsSide>> lfsSide_;  // per display vertex
    int innerSide_ = 0, outerSide_ = 0;
    glm::vec3 sideColor_[2] = {glm::vec3(0.86f, 0.22f, 0.18f), glm::vec3(0.18f, 0.42f, 0.92f)};
    LfsDifference diff_;
    float diffRange_ = 1e-6f;
    std::shared_ptr<const std::vector<double>> otherLfs_;
    const PipelineResult* otherRun_ = nullptr;
    std::string otherWhy_;
    std::shared_ptr<const Tessellation> display_;
    std::shared_ptr<const LimitSurface> surface_;
    std::shared_ptr<const std::vector<double>> lfs_;
    std::shared_ptr<const ValidatedMesh> mesh_;
    std::shared_ptr<const TessellationRates> rates_;
    std::vector<int> patchRate_;  // per patch, empty without rates
    int rateMin_ = 1, rateMax_ = 1;
    GpuMesh mesh3_;
    glm::vec3 lo_{0.0f}, hi_{0.0f};
    // Per triangle corner: the vertex buffer, (1-u-v, u, v) in the triangle's patch, the
    // tessellation vertex. Per triangle: its patch.
    std::vector<Vertex> cpu_;
    std::vector<glm::vec3> uvw_;
    std::vector<int> globalVertex_, triPatch_;
    std::vector<bool> patchTouches_;
    std::vector<std::array<bool, 3>> patchCornerEv_;
    std::vector<std::array<glm::vec3, 3>> patchCornerColor_;
    // lfs colour map: per display vertex, data range and the user's range.
    std::vector<float> lfsPerVertex_;
    bool hasLfs_ = false, lfsLog_ = false;
    float lfsDataMin_ = 0, lfsDataMax_ = 1, lfsMin_ = 0, lfsMax_ = 1;
};

}  // namespace

std::unique_ptr<Layer> makeSurfaceLayer(const LayerSpec& spec) { return std::make_unique<SurfaceLayer>(spec); }

}  // namespace explorer
