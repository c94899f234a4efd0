// "extraordinary": control vertices of valence != 6 as round markers coloured by valence,
// and the EV panel section: every EV with its Loop eigenstructure (valence, bounded or
// unbounded curvature, alpha) and the inner and outer maximal radius at it for the shown
// evaluator and for the comparison run's (the spike inspector, issue 9), then the focal and
// singular spheres per corner valence for both runs (core medial/SphereStatistics). A row click
// frames the camera on the EV and picks it. Alias "ev-panel" also opens (and scrolls to) the
// section.
#include "layers/Layer.h"
#include "ComparisonSpec.h"
#include "RunParameters.h"
#include "layers/Scene.h"

#include "Colormap.h"
#include "EvTable.h"

#include "medialoop/medial/MedialSpheres.h"
#include "medialoop/medial/SphereStatistics.h"
#include "medialoop/mesh/ExtraordinaryVertices.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace explorer {

using namespace medialoop;

namespace {

// "4.2e-2": two significant digits in six characters, so that four radii fit the panel.
void formatRadius(char* out, std::size_t size, double x) {
    if (!(x > 0)) {
        std::snprintf(out, size, "%.1g", x);
        return;
    }
    int e = int(std::floor(std::log10(x)));
    double m = x / std::pow(10.0, e);
    if (m >= 9.95) m /= 10, ++e;
    std::snprintf(out, size, "%.1fe%d", m, e);
}

// The sphere of side SIDE at foot vertex V of R, if R has spheres there. Foot vertex i is
// control vertex i (Tessellation's canonical order), so V is also the EV's vertex index.
const MedialSphere* sphereAt(const PipelineResult* r, int v, bool inner) {
    if (!r || !r->spheres) return nullptr;
    const auto& s = inner ? r->spheres->inner : r->spheres->outer;
    return std::size_t(v) < s.size() ? &s[std::size_t(v)] : nullptr;
}

void radiusCell(const MedialSphere* s, double diameter) {
    if (!s) {
        ImGui::TextDisabled("--");
        return;
    }
    if (s->status == SphereStatus::Unbounded) {
        ImGui::TextUnformatted("inf");
        return;
    }
    // The status says how far to trust the radius: colour as in the MA layers' status colouring.
    const glm::vec3 c = sphereStatusColor(int(s->status));
    const ImVec4 color = s->status == SphereStatus::Converged ? ImGui::GetStyle().Colors[ImGuiCol_Text]
                                                              : ImVec4(c.r, c.g, c.b, 1.0f);
    char text[16];
    formatRadius(text, sizeof text, s->radius / diameter);
    ImGui::TextColored(color, "%s", text);
}

class ExtraordinaryLayer final : public Layer {
public:
    using Layer::Layer;

    std::vector<std::string> aliases() const override { return {"ev-panel"}; }
    void applyAlias(const std::string&) override { openSection_ = true; }

    bool setTable(const std::string& spec) override {
        parseEvTableSpec(spec, filter_, sort_);
        sortGiven_ = true;
        return true;
    }

    std::string tableCsv(const PipelineResult* r, const PipelineResult* other) const override {
        if (!r || !r->mesh) return {};
        const std::vector<EvRow> rows = tableRows(r, other);
        return evTableCsv(rows, evTableOrder(rows, filter_, sort_), other != nullptr);
    }

    void build(const PipelineResult& r, const Scene& scene) override {
        countStatuses(&r, shownCounts_);
        countStatuses(scene.comparison(), otherCounts_);
        if (r.mesh == last_ && r.foot == lastFoot_) return;
        if (r.mesh != last_) selected_ = -1;  // a new foot tessellation only moves the markers
        last_ = r.mesh;
        lastFoot_ = r.foot;
        points_.clear();
        evs_.clear();
        available = false;
        if (!r.mesh) return;
        const TriMesh& m = r.mesh->mesh;
        evs_ = extraordinaryVertices(m);
        std::vector<Vertex> pts;
        for (const ExtraordinaryVertex& ev : evs_) {
            Vertex v;
            // On the limit surface: foot vertex i < V is control vertex i's limit point
            // (Tessellation.h); the control point lies off the surface, beside it.
            const std::size_t i = std::size_t(ev.vertex);
            v.pos = toGlm(r.foot && i < r.foot->vertices.size() ? r.foot->vertices[i].geom.p : m.points[i]);
            v.color = glm::vec4(valenceColor(ev.eigen.valence), 1.0f);
            pts.push_back(v);
        }
        points_.upload(pts, GL_POINTS);
        available = !pts.empty();
    }

    // The markers' colours by the valences this mesh has.
    std::vector<Legend> legends() const override {
        std::map<int, int> byValence;
        for (const ExtraordinaryVertex& ev : evs_) ++byValence[ev.eigen.valence];
        if (byValence.empty()) return {};
        Legend l;
        l.title = "extraordinary vertices by valence";
        for (const auto& [n, count] : byValence)
            l.swatches.emplace_back(valenceColor(n), "valence " + std::to_string(n) + ": " + std::to_string(count));
        return {l};
    }

    void draw(DrawPass pass, DrawContext& ctx, const Scene&) const override {
        if (pass != DrawPass::Features) return;
        LineStyle s;
        s.colorMode = 1;
        s.pointSize = ctx.pointSize;
        s.roundPoints = true;
        s.depthBias = 2e-3f;
        ctx.lines(points_, color, opacity, s);
    }

    void panelSection(PanelContext& ctx) override {
        if (openSection_) ImGui::SetNextItemOpen(true);
        char header[64];
        std::snprintf(header, sizeof header, "Extraordinary vertices (%zu)###evs", evs_.size());
        const bool open = ImGui::CollapsingHeader(header);
        if (openSection_) {
            ImGui::SetScrollHereY(0.0f);  // --layers ev-panel: the section at the panel's top
            openSection_ = false;
        }
        if (!open) return;
        const PipelineResult* r = ctx.shown;
        if (!r || !r->mesh || evs_.empty()) {
            ImGui::TextDisabled(r && r->mesh ? "no extraordinary vertices" : "no mesh");
            return;
        }
        const PipelineResult* other = ctx.comparison;
        const double D = r->mesh->stats.diameter;
        const char* here = LimitSurface::toString(r->params.evaluator);
        // The comparison run of the other evaluator is named by it; one of other parameters
        // (ComparisonSpec.h) by the parameters in which it differs.
        std::string there = LimitSurface::toString(r->params.evaluator == LimitSurface::Evaluator::Exact
                                                       ? LimitSurface::Evaluator::Bfr
                                                       : LimitSurface::Evaluator::Exact);
        if (other) {
            PipelineParams x = r->params;
            x.evaluator = other->params.evaluator;
            x.computeSampling = other->params.computeSampling;
            x.computeRates = other->params.computeRates;
            if (!sameRun(x, other->params)) there = "B, " + describeDifference(r->params, other->params);
        }
        ImGui::TextWrapped("Maximal radii at the EV in units of D. in/out: %s (approx level %d); in*/out*: %s "
                           "(comparison run). Click a row to frame and pick the EV.",
                           here, r->params.approxLevelSmooth, there.c_str());
        legendLine();
        if (!other) ImGui::TextDisabled("in*/out*: turn on the comparison run");
        const std::vector<EvRow> evRows = tableRows(r, other);
        filterControls(evRows);
        const ImGuiTableFlags flags = ImGuiTableFlags_ScrollY | ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersV |
                                      ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_ScrollX |
                                      ImGuiTableFlags_Sortable | ImGuiTableFlags_SortTristate;
        const int columns = other ? 8 : 6;
        ImGui::PushStyleVar(ImGuiStyleVar_CellPadding, ImVec2(3.0f, 1.0f));
        // Up to 16 rows visible (header included), the rest scrolls (meshes have ~100 EVs).
        const float rows = float(std::min<std::size_t>(evs_.size() + 1, 16)) + 0.5f;
        const bool table =
            ImGui::BeginTable("ev-table", columns, flags, ImVec2(0.0f, rows * ImGui::GetTextLineHeightWithSpacing()));
        ImGui::PopStyleVar();
        if (!table) return;
        ImGui::TableSetupScrollFreeze(0, 1);
        // Click a header to sort by it (again: descending, a third time: by vertex).
        // The table opens sorted as sort_ says (--ev-table's sort=, else by vertex).
        const auto column = [&](const char* label, EvColumn c) {
            ImGuiTableColumnFlags f = 0;
            if (c == sort_.column) f |= ImGuiTableColumnFlags_DefaultSort;
            if (c == sort_.column && !sort_.ascending) f |= ImGuiTableColumnFlags_PreferSortDescending;
            ImGui::TableSetupColumn(label, f, 0.0f, ImGuiID(c));
        };
        column("v", EvColumn::Vertex);
        column("n", EvColumn::Valence);
        column("curv", EvColumn::Curvature);
        column("alpha", EvColumn::Alpha);
        column("in", EvColumn::Inner);
        column("out", EvColumn::Outer);
        if (other) {
            column("in*", EvColumn::InnerB);
            column("out*", EvColumn::OuterB);
        }
        ImGui::TableHeadersRow();
        // A sort given on the command line stays until a header is clicked (ImGui's first specs
        // are the table's default, which may not yet know the sorted column: in*/out* without B).
        ImGuiTableSortSpecs* specs = ImGui::TableGetSortSpecs();
        if (specs && sortGiven_ && specs->SpecsDirty && !ImGui::IsMouseClicked(0)) {
            specs->SpecsDirty = false;
            specs = nullptr;
        }
        if (specs && specs->SpecsDirty) {
            sortGiven_ = false;
            if (specs->SpecsCount > 0) {
                sort_.column = EvColumn(specs->Specs[0].ColumnUserID);
                sort_.ascending = specs->Specs[0].SortDirection != ImGuiSortDirection_Descending;
            } else {
                sort_ = EvSort{};
            }
            specs->SpecsDirty = false;
        }
        for (int index : evTableOrder(evRows, filter_, sort_)) {
            const ExtraordinaryVertex& ev = evs_[std::size_t(index)];
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            char id[16];
            std::snprintf(id, sizeof id, "%d", ev.vertex);
            if (ImGui::Selectable(id, selected_ == ev.vertex, ImGuiSelectableFlags_SpanAllColumns)) {
                selected_ = ev.vertex;
                if (ctx.focusVertex) ctx.focusVertex(ev.vertex);
            }
            ImGui::TableNextColumn();
            ImGui::TextColored(ImVec4(valenceColor(ev.eigen.valence).r, valenceColor(ev.eigen.valence).g,
                                      valenceColor(ev.eigen.valence).b, 1.0f),
                               "%d", ev.eigen.valence);
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(ev.singular() ? "unb" : "bnd");
            ImGui::TableNextColumn();
            ImGui::Text("%.2f", ev.eigen.alpha);
            ImGui::TableNextColumn();
            radiusCell(sphereAt(r, ev.vertex, true), D);
            ImGui::TableNextColumn();
            radiusCell(sphereAt(r, ev.vertex, false), D);
            if (other) {
                ImGui::TableNextColumn();
                radiusCell(sphereAt(other, ev.vertex, true), D);
                ImGui::TableNextColumn();
                radiusCell(sphereAt(other, ev.vertex, false), D);
            }
        }
        ImGui::EndTable();
        statusTable(otherCounts_.spheres != nullptr);
    }

private:
    // The table's rows: every EV with both runs' radii (in D) and statuses.
    std::vector<EvRow> tableRows(const PipelineResult* r, const PipelineResult* other) const {
        std::vector<EvRow> rows;
        const double D = r->mesh->stats.diameter;
        for (const ExtraordinaryVertex& ev : evs_) {
            EvRow row;
            row.vertex = ev.vertex;
            row.valence = ev.eigen.valence;
            row.unbounded = ev.singular();
            row.alpha = ev.eigen.alpha;
            const MedialSphere* s[4] = {sphereAt(r, ev.vertex, true), sphereAt(r, ev.vertex, false),
                                        sphereAt(other, ev.vertex, true), sphereAt(other, ev.vertex, false)};
            for (int k = 0; k < 4; ++k) {
                row.radius[k] = !s[k] ? std::nan("")
                                : s[k]->status == SphereStatus::Unbounded ? HUGE_VAL
                                                                          : s[k]->radius / D;
                row.status[k] = s[k] ? int(s[k]->status) : -1;
            }
            rows.push_back(row);
        }
        return rows;
    }

    // Valence, curvature and status filters, and how many rows pass.
    void filterControls(const std::vector<EvRow>& rows) {
        const std::vector<int> valences = evValences(rows);
        const std::string current = filter_.valence > 0 ? std::to_string(filter_.valence) : "all";
        ImGui::SetNextItemWidth(70.0f);
        if (ImGui::BeginCombo("valence##evf", current.c_str())) {
            if (ImGui::Selectable("all", filter_.valence == 0)) filter_.valence = 0;
            for (int n : valences)
                if (ImGui::Selectable(std::to_string(n).c_str(), filter_.valence == n)) filter_.valence = n;
            ImGui::EndCombo();
        }
        ImGui::SameLine();
        int c = int(filter_.curvature);
        const char* curvatures[] = {"any", "bounded", "unbounded"};
        ImGui::SetNextItemWidth(90.0f);
        if (ImGui::Combo("curv##evf", &c, curvatures, 3)) filter_.curvature = EvFilter::Curvature(c);
        // The statuses worth narrowing to: focal, iteration cap, singular (SphereStatus values).
        const int statuses[] = {-1, int(SphereStatus::Focal), int(SphereStatus::IterationCap), int(SphereStatus::Singular)};
        const char* statusNames[] = {"any status", "focal", "iteration cap", "singular"};
        int s = 0;
        for (int i = 0; i < 4; ++i)
            if (statuses[i] == filter_.status) s = i;
        ImGui::SetNextItemWidth(110.0f);
        if (ImGui::Combo("spheres##evf", &s, statusNames, 4)) filter_.status = statuses[s];
        const std::size_t shown = evTableOrder(rows, filter_, EvSort{}).size();
        if (shown != rows.size()) ImGui::TextDisabled("%zu of %zu EVs pass the filter", shown, rows.size());
    }

    static void legendLine() {
        const glm::vec3 f = sphereStatusColor(int(SphereStatus::Focal)), s = sphereStatusColor(int(SphereStatus::Singular)),
                        i = sphereStatusColor(int(SphereStatus::IterationCap));
        ImGui::TextColored(ImVec4(f.r, f.g, f.b, 1.0f), "focal");
        ImGui::SameLine();
        ImGui::TextColored(ImVec4(s.r, s.g, s.b, 1.0f), "singular");
        ImGui::SameLine();
        ImGui::TextColored(ImVec4(i.r, i.g, i.b, 1.0f), "iteration cap");
        ImGui::SameLine();
        ImGui::TextUnformatted("inf unbounded");
    }

    // Inner plus outer spheres of one run by the corner valence of their foot point.
    struct Counts {
        std::shared_ptr<const MedialSpheres> spheres;  // what they were counted from
        StatusCounts away{};
        std::map<int, StatusCounts> byValence;
    };
    static void countStatuses(const PipelineResult* r, Counts& c) {
        const auto spheres = r ? r->spheres : nullptr;
        if (spheres == c.spheres) return;
        c = Counts{};
        if (!spheres || !r->surface || !r->foot) return;
        c.spheres = spheres;
        for (const auto* side : {&spheres->inner, &spheres->outer}) {
            const StatusByValence s = statusByCornerValence(*r->surface, *r->foot, *side);
            for (int i = 0; i < kSphereStatusCount; ++i) c.away[std::size_t(i)] += s.awayFromEvs[std::size_t(i)];
            for (const auto& [n, counts] : s.nearEvOfValence)
                for (int i = 0; i < kSphereStatusCount; ++i) c.byValence[n][std::size_t(i)] += counts[std::size_t(i)];
        }
    }

    // Spheres (inner + outer) whose foot point is in an EV's corner sub-patch, per valence:
    // all, focal, singular; starred columns the comparison run's (its feet may differ: the
    // singular rings follow each evaluator's own surface).
    void statusTable(bool withOther) const {
        if (!shownCounts_.spheres) return;
        ImGui::TextUnformatted("Spheres near EVs (inner + outer), by valence:");
        const int columns = withOther ? 7 : 4;
        ImGui::PushStyleVar(ImGuiStyleVar_CellPadding, ImVec2(3.0f, 1.0f));
        const bool table = ImGui::BeginTable("ev-status", columns, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersV |
                                                                       ImGuiTableFlags_SizingFixedFit);
        ImGui::PopStyleVar();
        if (!table) return;
        for (const char* h : {"n", "all", "focal", "sing"}) ImGui::TableSetupColumn(h);
        if (withOther)
            for (const char* h : {"all*", "focal*", "sing*"}) ImGui::TableSetupColumn(h);
        ImGui::TableHeadersRow();
        auto cells = [](const StatusCounts* c) {
            int all = 0;
            if (c)
                for (int x : *c) all += x;
            ImGui::TableNextColumn();
            ImGui::Text("%d", all);
            ImGui::TableNextColumn();
            ImGui::Text("%d", c ? (*c)[std::size_t(SphereStatus::Focal)] : 0);
            ImGui::TableNextColumn();
            ImGui::Text("%d", c ? (*c)[std::size_t(SphereStatus::Singular)] : 0);
        };
        auto find = [](const Counts& c, int n) -> const StatusCounts* {
            if (n == 6) return &c.away;
            auto it = c.byValence.find(n);
            return it == c.byValence.end() ? nullptr : &it->second;
        };
        std::vector<int> valences;
        for (const auto& kv : shownCounts_.byValence) valences.push_back(kv.first);
        valences.push_back(6);  // the row of foot points away from every EV
        for (int n : valences) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            if (n == 6)
                ImGui::TextUnformatted("away");
            else
                ImGui::Text("%d", n);
            cells(find(shownCounts_, n));
            if (withOther) cells(find(otherCounts_, n));
        }
        ImGui::EndTable();
    }

    Counts shownCounts_, otherCounts_;
    std::shared_ptr<const ValidatedMesh> last_;
    std::shared_ptr<const Tessellation> lastFoot_;
    GpuMesh points_;
    std::vector<ExtraordinaryVertex> evs_;
    int selected_ = -1;
    bool openSection_ = false;
    EvFilter filter_;
    bool sortGiven_ = false;  // sort_ from setTable(): kept over ImGui's default specs
    EvSort sort_;
};

}  // namespace

std::unique_ptr<Layer> makeExtraordinaryLayer(const LayerSpec& spec) {
    return std::make_unique<ExtraordinaryLayer>(spec);
}

}  // namespace explorer
