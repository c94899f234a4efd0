// The ImGui panel (Explorer::drawPanel).
#include "Explorer.h"
#include "PanelText.h"

#include "medialoop/base/Parameters.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <thread>

namespace explorer {

using namespace medialoop;

namespace {

const ImVec4 kWarningColour(1.0f, 0.75f, 0.3f, 1.0f), kErrorColour(1.0f, 0.35f, 0.3f, 1.0f),
    kNoteColour(0.55f, 0.85f, 0.55f, 1.0f);
// The progress rows take this many rows always (a full run has six stages), so that nothing
// below them moves as stages start; more stages scroll inside.
constexpr int kProgressRows = 6;

// An integer parameter: +/- buttons step by one, typing is clamped to RANGE (a slider of
// 1..128 jumped several levels per pixel).
bool intParameter(const char* label, int& value, const IntRange& range, int hi = 0) {
    const int top = hi > 0 ? hi : range.hi;
    const int before = value;
    ImGui::InputInt(label, &value, 1, 1);
    value = std::clamp(value, range.lo, top);
    return value != before;
}

// The two knobs that bound how far the computed lfs may exceed the true one (issue 21),
// clamped to the ranges the pipeline accepts: a typed value cannot reach it out of range.
void lfsAccuracyControls(PipelineParams& p) {
    float target = float(p.lfsErrorTarget);
    if (ImGui::SliderFloat("lfs error target", &target, 0.0f, 0.2f, target > 0 ? "%.3f" : "off",
                           ImGuiSliderFlags_AlwaysClamp))
        p.lfsErrorTarget = target;
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("refine the foot points where the estimated relative lfs error eta exceeds this, and "
                          "test eps against lfs / (1 + eta) (0: off, lfs of the uniform soups)");
    // The usual choices, and a value given on the command line as a fifth.
    double accuracies[] = {0.0, 1e-2, 1e-3, 1e-4, p.nearFocalAccuracy};
    char custom[32];
    std::snprintf(custom, sizeof custom, "%g", p.nearFocalAccuracy);
    const char* names[] = {"off (tau test)", "1e-2", "1e-3", "1e-4", custom};
    int a = 4;
    for (int i = 3; i >= 0; --i)
        if (p.nearFocalAccuracy == accuracies[i]) a = i;
    if (ImGui::Combo("near-focal accuracy", &a, names, a == 4 ? 5 : 4)) p.nearFocalAccuracy = accuracies[a];
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("relative accuracy of the radii near focal points, from the surface next to the foot "
                          "point (off: the tau test alone, radii up to 15 %% too large there)");
}

}  // namespace

// Run B: which parameter it changes (one here; --compare-with takes several), and the split
// view. The comparison reruns by itself (ensureComparison) when the spec changes.
void Explorer::comparisonControls() {
    // One truth for both boxes: unticking B also ends the split view, side by side needs B.
    bool compare = comparisonWanted();
    if (ImGui::Checkbox("comparison run B", &compare)) {
        opt.compare = compare;
        if (!compare) opt.sideBySide = false;
    }
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("a second run of the shown parameters with one changed: the EV panel's starred radii, "
                          "the lfs A - B map and the side-by-side view");
    ImGui::SameLine();
    if (ImGui::Checkbox("side by side", &opt.sideBySide) && opt.sideBySide) opt.compare = true;
    if (!comparisonWanted()) return;
    if (opt.sideBySide) {
        // Each run has its own scene; the layer rows below edit both, or one of them.
        int target = opt.linkRuns ? 0 : panelEditsB ? 2 : 1;
        ImGui::TextUnformatted("layer rows edit:");
        ImGui::SameLine();
        ImGui::RadioButton("A and B", &target, 0);
        ImGui::SameLine();
        ImGui::RadioButton("A", &target, 1);
        ImGui::SameLine();
        ImGui::RadioButton("B", &target, 2);
        opt.linkRuns = target == 0;
        panelEditsB = target == 2;
    }
    ComparisonSpec& c = opt.compareWith;
    const char* keys[] = {"other evaluator", "level l", "approx level", "method", "eps"};
    int key = c.level ? 1 : c.approxLevel ? 2 : c.method ? 3 : c.eps ? 4 : 0;
    const PipelineParams& a = opt.params;
    if (ImGui::Combo("B changes", &key, keys, int(std::size(keys)))) {
        c = ComparisonSpec{};
        if (key == 1) c.level = std::max(1, a.level / 2);
        if (key == 2) c.approxLevel = std::max(kApproxLevel.lo, a.approxLevelSmooth - 2);
        if (key == 3) c.method = a.method == MedialMethod::Smooth ? MedialMethod::VoronoiPoles : MedialMethod::Smooth;
        if (key == 4) c.eps = a.eps > 0.5 ? a.eps / 2 : std::min(1.0, a.eps * 2);
    }
    if (c.level) intParameter("B: level l", *c.level, kFootLevel, 32);
    if (c.approxLevel) intParameter("B: approx level", *c.approxLevel, kApproxLevel);
    if (c.method) {
        int m = 0;
        const char* methods[std::size(kMedialMethods)];
        for (std::size_t i = 0; i < std::size(kMedialMethods); ++i) {
            methods[i] = toString(kMedialMethods[i]);
            if (kMedialMethods[i] == *c.method) m = int(i);
        }
        if (ImGui::Combo("B: method", &m, methods, int(std::size(kMedialMethods)))) c.method = kMedialMethods[std::size_t(m)];
    }
    if (c.eps) {
        float e = float(*c.eps);
        if (ImGui::SliderFloat("B: eps", &e, 0.05f, 1.0f, "%.2f", ImGuiSliderFlags_AlwaysClamp)) c.eps = e;
    }
    if (shown) textWrapped("A | B: " + describeDifference(shown->params, comparisonParams(shown->params)));
}

void Explorer::drawPanel(int w, int h) {
    (void)w;
    // The panel spans the window's height every frame: clamped once by a small window, it
    // stayed short after the window grew again and hid Run (the size was set at first use only).
    const float displayH = ImGui::GetIO().DisplaySize.y > 0 ? ImGui::GetIO().DisplaySize.y : float(h);
    const float panelH = std::max(100.0f, displayH - 16.0f);
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_Always);
    ImGui::SetNextWindowSizeConstraints(ImVec2(340, panelH), ImVec2(360, panelH));
    ImGui::SetNextWindowSize(ImVec2(350, panelH), ImGuiCond_FirstUseEver);
    ImGui::Begin("medialoop explorer", nullptr, ImGuiWindowFlags_NoMove);
    ImGui::PushItemWidth(-150.0f);

    if (opt.hideTimings)
        ImGui::TextUnformatted("frame -- ms (timings hidden)");
    else
        ImGui::Text("frame %.1f ms (max %.1f), render %.2f ms", avgFrameMs(), maxFrameMs(), lastRenderMs);

    // --- mesh and run -------------------------------------------------------------------
    if (ImGui::CollapsingHeader("Mesh and pipeline", ImGuiTreeNodeFlags_DefaultOpen)) {
        ImGui::InputText("mesh", meshPathBuf, sizeof meshPathBuf);
        if (ImGui::IsItemHovered() && meshPathBuf[0]) ImGui::SetTooltip("%s", meshPathBuf);
        if (!assets.empty()) {
            const std::string cur = meshPathBuf;
            const std::string preview = cur.empty() ? "(assets)" : std::filesystem::path(cur).filename().string();
            if (ImGui::BeginCombo("assets", preview.c_str())) {
                for (const auto& a : assets) {
                    const std::string name = std::filesystem::path(a).filename().string();
                    // Choosing a mesh is asking to see it: it runs at once (issue 23).
                    if (ImGui::Selectable(name.c_str(), a == cur)) {
                        std::snprintf(meshPathBuf, sizeof meshPathBuf, "%s", a.c_str());
                        runAfterPanel = true;
                    }
                }
                ImGui::EndCombo();
            }
        } else {
            textWrapped("no meshes in " + opt.assetsDir);
        }
        PipelineParams& p = opt.params;
        intParameter("level l", p.level, kFootLevel, 32);
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("foot points: the limit surface tessellated with l segments per control edge; "
                              "a medial sphere grows at each (cost ~ l^2)");
        intParameter("singular rings", p.singularRings, kSingularRings, 10);
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("foot-point rings toward valence-3 and >= 7 EVs (0: uniform foot points)");
        intParameter("start level l'", p.startLevel, kStartLevel, 64);
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("start values of the closest-point searches: at most l' segments per patch edge "
                              "(finer: fewer Newton steps, more memory)");
        intParameter("tol exp m", p.tolExp, kTolExp);
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("sphere tolerance tau_mesh = D 10^-m: a sphere is empty when no surface point is "
                              "closer than r - tau to its centre");
        float eps = float(p.eps);
        if (ImGui::SliderFloat("eps", &eps, 0.05f, 1.0f, "%.2f", ImGuiSliderFlags_AlwaysClamp)) p.eps = eps;
        int criterion = p.criterion == EpsCriterion::Seed ? 1 : 0;
        const char* criteria[] = {toString(EpsCriterion::Tight), toString(EpsCriterion::Seed)};
        if (ImGui::Combo("eps criterion", &criterion, criteria, 2))
            p.criterion = criterion == 1 ? EpsCriterion::Seed : EpsCriterion::Tight;
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("tight: sup d(p, corners) - eps lfs(p) < 0, certified (default); "
                              "seed: lfs(c) > 3r/eps, Eq. 3.13 (8-10x more triangles)");
        int evaluator = p.evaluator == LimitSurface::Evaluator::Exact ? 1 : 0;
        const char* evaluators[] = {LimitSurface::toString(LimitSurface::Evaluator::Bfr),
                                    LimitSurface::toString(LimitSurface::Evaluator::Exact)};
        if (ImGui::Combo("evaluator", &evaluator, evaluators, 2))
            p.evaluator = evaluator == 1 ? LimitSurface::Evaluator::Exact : LimitSurface::Evaluator::Bfr;
        intParameter("approx level", p.approxLevelSmooth, kApproxLevel);
        lfsAccuracyControls(p);
        int method = 0;
        const char* methods[std::size(kMedialMethods)];
        for (std::size_t i = 0; i < std::size(kMedialMethods); ++i) {
            methods[i] = toString(kMedialMethods[i]);
            if (kMedialMethods[i] == p.method) method = int(i);
        }
        if (ImGui::Combo("method", &method, methods, int(std::size(kMedialMethods))))
            p.method = kMedialMethods[std::size_t(method)];
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("medial spheres and MA soups: smooth (this project), or a baseline on the same foot "
                              "points: Voronoi poles, shrinking ball on the points, power crust's power shape");
        comparisonControls();
        const IntRange threadRange{"threads", 0, int(std::max(1u, std::thread::hardware_concurrency()))};
        intParameter("threads (0=auto)", opt.threads, threadRange);
        ImGui::Checkbox("cache", &p.useCache);
        ImGui::SameLine();
        ImGui::Checkbox("auto-run", &autoRun.enabled);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("rerun in the background when a parameter changes");
        if (ImGui::Button("Run") || runAfterPanel) runPipeline(false);
        runAfterPanel = false;
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) {
            model.cancel();
            comparison.cancel();
        }
        ImGui::SameLine();
        ImGui::TextUnformatted(model.busy() ? "running..." : "idle");
        // One line, always there: is the view of the panel's parameters?
        if (parametersStale())
            textLine(autoRun.enabled ? "parameters changed - auto-run soon" : "parameters changed - Run", &kWarningColour);
        else if (shown && shown->cancelled)
            textLine("cancelled: Run to compute again", &kWarningColour);
        else if (shown && !shown->error.empty())
            textLine("the run failed: " + shown->error, &kWarningColour);
        else if (shown && shown->axisFromCache)
            textLine("medial axis from the cache", &kNoteColour);
        else
            ImGui::TextDisabled("%s", shown ? "view is of these parameters" : "no run yet");

        const std::vector<StageState> stages = model.stages();
        const float rowHeight = ImGui::GetFrameHeightWithSpacing();
        ImGui::BeginChild("##progress", ImVec2(0.0f, rowHeight * (kProgressRows + 1)), false);
        for (const StageState& st : stages) {
            char overlay[128];
            if (opt.hideTimings)
                std::snprintf(overlay, sizeof overlay, "%s  %.0f%%", st.name.c_str(), st.fraction * 100.0);
            else
                std::snprintf(overlay, sizeof overlay, "%s  %.0f%%  %.2f s%s", st.name.c_str(), st.fraction * 100.0,
                              st.seconds, st.done ? "" : " ...");
            ImGui::ProgressBar(float(st.fraction), ImVec2(-1.0f, 0.0f), overlay);
        }
        if (comparisonWanted() && comparison.busy()) ImGui::TextDisabled("comparison run: running...");
        ImGui::EndChild();
        if (shown && shown->mesh && !shown->mesh->warnings.empty()) {
            // Repairs validation made to the control mesh (MeshValidation.h): the surface shown is
            // of the repaired mesh, not of the file as written.
            for (const std::string& w : shown->mesh->warnings) textWrapped("warning: " + w, &kWarningColour);
        }
        if (shown && !shown->error.empty()) textWrapped("error: " + shown->error, &kErrorColour);
    }

    // --- layers: the registry's list, then each layer's settings ----------------------
    PanelContext ctx;
    Scene& edited = editedScene();
    const bool editsB = &edited == &sceneB;
    ctx.shown = editsB ? sceneB.result() : shown.get();
    ctx.comparison = edited.comparison();
    ctx.focusVertex = [this](int v) { focusVertex(v); };
    ctx.framePick = [this] { framePick(); };
    ctx.hideTimings = opt.hideTimings;
    ctx.displayLevel = opt.displayLevel;
    ctx.setDisplayLevel = [this](int level) { setDisplayLevel(level); };
    if (ImGui::CollapsingHeader(editsB ? "Layers of run B###Layers" : "Layers###Layers", ImGuiTreeNodeFlags_DefaultOpen)) {
        int i = 0;
        for (const auto& layer : edited.layers()) {
            Layer& l = *layer;
            ImGui::PushID(i++);
            if (!l.available) ImGui::PushStyleVar(ImGuiStyleVar_Alpha, 0.5f);
            ImGui::ColorEdit3("##c", &l.color.x, ImGuiColorEditFlags_NoInputs);
            ImGui::SameLine();
            ImGui::Checkbox(l.label(), &l.visible);
            if (l.hasOpacitySlider()) {
                ImGui::SameLine(260);
                ImGui::SetNextItemWidth(-1);
                ImGui::SliderFloat("##o", &l.opacity, 0.05f, 1.0f, "%.2f", ImGuiSliderFlags_AlwaysClamp);
            }
            if (!l.available) ImGui::PopStyleVar();
            l.panelRow(ctx);
            ImGui::PopID();
        }
        for (const auto& l : edited.layers()) l->panelSettings(ctx);
        ImGui::Checkbox("clipping plane", &settings.clip.enabled);
        ImGui::SameLine();  // the slice view's toggle on the same row: the panel below keeps its place
        slice.panelToggle();
        // The slice view cuts at the same plane, so its sliders show for either.
        if (settings.clip.enabled || slice.open) {
            ImGui::SliderFloat("azimuth", &settings.clip.azimuthDeg, -180.0f, 180.0f, "%.0f deg", ImGuiSliderFlags_AlwaysClamp);
            ImGui::SliderFloat("elevation", &settings.clip.elevationDeg, -90.0f, 90.0f, "%.0f deg", ImGuiSliderFlags_AlwaysClamp);
            ImGui::SliderFloat("offset", &settings.clip.offset, -1.0f, 1.0f, "%.2f", ImGuiSliderFlags_AlwaysClamp);
        }
        slice.panelSettings();
        ImGui::SliderFloat("outer MA box", &settings.outerBoxScale, 1.0f, 4.0f, "%.2fx bbox", ImGuiSliderFlags_AlwaysClamp);
        if (ImGui::Button("Reload shaders")) {
            try {
                renderer.reloadShaders();
                notify("shaders reloaded from " + renderer.shaderDir());
            } catch (const std::exception& e) {
                notify(e.what(), true);
            }
        }
    }

    // --- the layers' own sections (picked medial spheres) ------------------------------
    for (const auto& l : edited.layers()) l->panelSection(ctx);

    // --- statistics ---------------------------------------------------------------------
    if (ImGui::CollapsingHeader("Statistics")) {
        if (shown && shown->mesh) {
            const MeshStatistics& s = shown->mesh->stats;
            textWrapped(format("control: V %d  E %d  F %d  genus %d", s.vertices, s.edges, s.faces, s.genus));
            textWrapped(format("extraordinary vertices %d, D = %.4g", s.extraordinaryVertices, s.diameter));
        }
        if (shown && shown->foot)
            textWrapped(format("foot points: %zu (level %d)", shown->foot->vertices.size(), shown->foot->level));
        for (const auto& l : scene.layers()) l->panelStatistics(ctx);
        if (shown && shown->axisFromCache) ImGui::TextUnformatted("medial axis from cache");
        if (!opt.hideTimings) ImGui::Text("layer upload %.1f ms", scene.rebuildSeconds * 1000.0);
    }

    // --- camera, export -----------------------------------------------------------------
    if (ImGui::CollapsingHeader("Camera and export", ImGuiTreeNodeFlags_DefaultOpen)) {
        if (ImGui::Button("Save camera")) saveCamera();
        ImGui::SameLine();
        if (ImGui::Button("Load camera")) loadCamera();
        ImGui::SameLine();
        if (ImGui::Button("Frame (F)")) onKey('F', false);
        if (ImGui::Button("Export OBJ")) exportObj();
        ImGui::SameLine();
        if (ImGui::Button("Screenshot (P)")) wantsScreenshot = true;
        ImGui::SameLine();
        ImGui::Checkbox("legend in view", &legend);
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("the colour bars (with units) and marker legends of the shown layers in the 3D view, "
                              "also with the panel hidden (U) and in screenshots");
        ImGui::TextDisabled("drag: orbit, right/middle: pan, wheel: zoom");
        ImGui::TextDisabled("F frame, R reset, arrows orbit, U hide panel");
        if (!status.empty()) textWrapped(status, statusIsError ? &kErrorColour : &kNoteColour);
    }
    ImGui::PopItemWidth();
    ImGui::End();
}

}  // namespace explorer
