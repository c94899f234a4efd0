// The ImGui panel (Explorer::drawPanel).
#include "Colormap.h"
#include "Explorer.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <thread>

namespace explorer {

using namespace medialoop;

namespace {

void lfsLegend(Layers& L) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 p = ImGui::GetCursorScreenPos();
    const float w = ImGui::GetContentRegionAvail().x, h = 14.0f;
    const int n = 48;
    for (int i = 0; i < n; ++i) {
        const glm::vec3 a = viridis(float(i) / float(n)), b = viridis(float(i + 1) / float(n));
        const ImU32 ca = ImGui::ColorConvertFloat4ToU32(ImVec4(a.r, a.g, a.b, 1.0f));
        const ImU32 cb = ImGui::ColorConvertFloat4ToU32(ImVec4(b.r, b.g, b.b, 1.0f));
        dl->AddRectFilledMultiColor(ImVec2(p.x + w * float(i) / float(n), p.y),
                                    ImVec2(p.x + w * float(i + 1) / float(n), p.y + h), ca, cb, cb, ca);
    }
    ImGui::Dummy(ImVec2(w, h));
    auto value = [&](float t) {
        return L.lfsLog ? std::exp(std::log(L.lfsMin) + t * (std::log(L.lfsMax) - std::log(L.lfsMin)))
                        : L.lfsMin + t * (L.lfsMax - L.lfsMin);
    };
    ImGui::Text("%.3g", double(value(0.0f)));
    ImGui::SameLine(w * 0.5f - 20.0f);
    ImGui::Text("%.3g", double(value(0.5f)));
    ImGui::SameLine(std::max(w - 50.0f, 0.0f));
    ImGui::Text("%.3g", double(value(1.0f)));
}

// One swatch per recursion depth, in the eps layer's colours, labelled with the depth.
void depthLegend(int maxDepth) {
    if (maxDepth < 0) return;
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 p = ImGui::GetCursorScreenPos();
    const float w = ImGui::GetContentRegionAvail().x, h = 14.0f;
    const int n = maxDepth + 1;
    for (int d = 0; d < n; ++d) {
        const glm::vec3 c = depthColor(d, maxDepth);
        const float x0 = p.x + w * float(d) / float(n), x1 = p.x + w * float(d + 1) / float(n);
        dl->AddRectFilled(ImVec2(x0, p.y), ImVec2(x1 - 1.0f, p.y + h),
                          ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, 1.0f)));
        char label[16];
        std::snprintf(label, sizeof label, "%d", d);
        const ImVec4 ink = (c.r + c.g + c.b) > 1.5f ? ImVec4(0, 0, 0, 1) : ImVec4(1, 1, 1, 1);
        dl->AddText(ImVec2(x0 + 2.0f, p.y), ImGui::ColorConvertFloat4ToU32(ink), label);
    }
    ImGui::Dummy(ImVec2(w, h));
}

}  // namespace

void Explorer::drawPanel(int w, int h) {
    (void)w;
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_Always);
    ImGui::SetNextWindowSizeConstraints(ImVec2(340, 100), ImVec2(360, float(h) - 16.0f));
    ImGui::SetNextWindowSize(ImVec2(350, float(h) - 16.0f), ImGuiCond_FirstUseEver);
    ImGui::Begin("medialoop explorer", nullptr, ImGuiWindowFlags_NoMove);
    ImGui::PushItemWidth(-150.0f);

    if (opt.hideTimings)
        ImGui::TextUnformatted("frame -- ms (timings hidden)");
    else
        ImGui::Text("frame %.1f ms (max %.1f), render %.2f ms", avgFrameMs(), maxFrameMs(), lastRenderMs);

    // --- mesh and run -------------------------------------------------------------------
    if (ImGui::CollapsingHeader("Mesh and pipeline", ImGuiTreeNodeFlags_DefaultOpen)) {
        ImGui::InputText("mesh", meshPathBuf, sizeof meshPathBuf);
        if (!assets.empty()) {
            const std::string cur = meshPathBuf;
            const std::string preview = cur.empty() ? "(assets)" : std::filesystem::path(cur).filename().string();
            if (ImGui::BeginCombo("assets", preview.c_str())) {
                for (const auto& a : assets) {
                    const std::string name = std::filesystem::path(a).filename().string();
                    if (ImGui::Selectable(name.c_str(), a == cur))
                        std::snprintf(meshPathBuf, sizeof meshPathBuf, "%s", a.c_str());
                }
                ImGui::EndCombo();
            }
        } else {
            ImGui::TextDisabled("no meshes in %s", opt.assetsDir.c_str());
        }
        PipelineParams& p = opt.params;
        ImGui::SliderInt("level l", &p.level, 1, 32);
        ImGui::SliderInt("start level l'", &p.startLevel, 1, 32);
        ImGui::SliderInt("tol exp m", &p.tolExp, 2, 12);
        float eps = float(p.eps);
        if (ImGui::SliderFloat("eps", &eps, 0.05f, 1.0f, "%.2f")) p.eps = eps;
        ImGui::SliderInt("approx level", &p.approxLevelSmooth, 1, 10);
        ImGui::SliderInt("threads (0=auto)", &opt.threads, 0, int(std::max(1u, std::thread::hardware_concurrency())));
        ImGui::Checkbox("cache", &p.useCache);
        if (ImGui::Button("Run")) runPipeline(false);
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) model.cancel();
        ImGui::SameLine();
        ImGui::TextUnformatted(model.busy() ? "running..." : "idle");

        for (const StageState& s : model.stages()) {
            char overlay[128];
            if (opt.hideTimings)
                std::snprintf(overlay, sizeof overlay, "%s  %.0f%%", s.name.c_str(), s.fraction * 100.0);
            else
                std::snprintf(overlay, sizeof overlay, "%s  %.0f%%  %.2f s%s", s.name.c_str(), s.fraction * 100.0,
                              s.seconds, s.done ? "" : " ...");
            ImGui::ProgressBar(float(s.fraction), ImVec2(-1.0f, 0.0f), overlay);
        }
        if (shown && !shown->error.empty()) {
            ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.35f, 0.3f, 1.0f));
            ImGui::TextWrapped("error: %s", shown->error.c_str());
            ImGui::PopStyleColor();
        }
    }

    // --- layers -------------------------------------------------------------------------
    if (ImGui::CollapsingHeader("Layers", ImGuiTreeNodeFlags_DefaultOpen)) {
        for (int i = 0; i < kLayerCount; ++i) {
            Layer& l = layers.layers[std::size_t(i)];
            ImGui::PushID(i);
            if (!l.available) ImGui::PushStyleVar(ImGuiStyleVar_Alpha, 0.5f);
            ImGui::ColorEdit3("##c", &l.color.x, ImGuiColorEditFlags_NoInputs);
            ImGui::SameLine();
            ImGui::Checkbox(l.label, &l.visible);
            if (i == int(LayerId::Surface) || i == int(LayerId::MaInner) || i == int(LayerId::MaOuter) ||
                i == int(LayerId::Spheres)) {
                ImGui::SameLine(260);
                ImGui::SetNextItemWidth(-1);
                ImGui::SliderFloat("##o", &l.opacity, 0.05f, 1.0f, "%.2f");
            }
            if (!l.available) ImGui::PopStyleVar();
            if (i == int(LayerId::Eps) && l.visible && layers.epsSamples > 0) depthLegend(layers.epsMaxDepth);
            ImGui::PopID();
        }
        int c = int(layers.coloring());
        const char* modes[] = {"uniform", "patch colours", "extraordinary patches", "lfs (viridis)"};
        if (ImGui::Combo("surface colour", &c, modes, 4)) layers.setColoring(SurfaceColoring(c));
        int dl = opt.displayLevel;
        if (ImGui::SliderInt("display level", &dl, 2, 16) && dl != opt.displayLevel) {
            opt.displayLevel = dl;
            if (shown) {
                layers.rebuild(*shown, dl);
            }
        }
        if (layers.hasLfs) {
            ImGui::Checkbox("log lfs", &layers.lfsLog);
            ImGui::DragFloatRange2("lfs range", &layers.lfsMin, &layers.lfsMax, (layers.lfsDataMax - layers.lfsDataMin) / 200.0f,
                                   layers.lfsDataMin * 0.0f, layers.lfsDataMax * 2.0f, "%.4g");
            layers.lfsMin = std::max(layers.lfsMin, 1e-12f);
            layers.lfsMax = std::max(layers.lfsMax, layers.lfsMin * 1.0001f);
            if (ImGui::SmallButton("reset range")) {
                layers.lfsMin = layers.lfsDataMin;
                layers.lfsMax = layers.lfsDataMax;
            }
            lfsLegend(layers);
        }
        ImGui::Checkbox("clipping plane", &settings.clip.enabled);
        if (settings.clip.enabled) {
            ImGui::SliderFloat("azimuth", &settings.clip.azimuthDeg, -180.0f, 180.0f, "%.0f deg");
            ImGui::SliderFloat("elevation", &settings.clip.elevationDeg, -90.0f, 90.0f, "%.0f deg");
            ImGui::SliderFloat("offset", &settings.clip.offset, -1.0f, 1.0f, "%.2f");
        }
        ImGui::SliderFloat("outer MA box", &settings.outerBoxScale, 1.0f, 4.0f, "%.2fx bbox");
        if (ImGui::Button("Reload shaders")) {
            try {
                renderer.reloadShaders();
                notify("shaders reloaded from " + renderer.shaderDir());
            } catch (const std::exception& e) {
                notify(e.what());
            }
        }
    }

    // --- picked sphere ------------------------------------------------------------------
    if (ImGui::CollapsingHeader("Medial spheres (click the surface)", ImGuiTreeNodeFlags_DefaultOpen)) {
        const PickInfo& p = layers.pickInfo;
        if (!p.valid) {
            ImGui::TextDisabled("no foot point picked");
        } else {
            ImGui::Text("foot vertex %d", p.vertex);
            ImGui::Text("foot   (%.4g, %.4g, %.4g)", double(p.foot.x), double(p.foot.y), double(p.foot.z));
            ImGui::Text("normal (%.3f, %.3f, %.3f)", double(p.normal.x), double(p.normal.y), double(p.normal.z));
            if (p.hasSpheres) {
                for (int side = 0; side < 2; ++side) {
                    const MedialSphere& s = side == 0 ? p.inner : p.outer;
                    if (s.status == SphereStatus::Unbounded) {
                        ImGui::Text("%s: unbounded", side == 0 ? "inner" : "outer");
                        continue;
                    }
                    ImGui::Text("%s: r = %.5g  (%s, %d it)", side == 0 ? "inner" : "outer", s.radius,
                                toString(s.status), s.iterations);
                    ImGui::Text("   touch (%.4g, %.4g, %.4g) patch %d", s.touch.x(), s.touch.y(), s.touch.z(),
                                s.touchPatch);
                }
            } else {
                ImGui::TextDisabled("no spheres computed");
            }
            if (p.hasLfs) ImGui::Text("lfs = %.5g", p.lfs);
        }
    }

    // --- statistics ---------------------------------------------------------------------
    if (ImGui::CollapsingHeader("Statistics")) {
        if (shown && shown->mesh) {
            const MeshStatistics& s = shown->mesh->stats;
            ImGui::Text("control: V %d  E %d  F %d  genus %d", s.vertices, s.edges, s.faces, s.genus);
            ImGui::Text("extraordinary vertices %d, D = %.4g", s.extraordinaryVertices, s.diameter);
        }
        ImGui::Text("display tessellation: %d triangles (level %d)", layers.displayTriangles, layers.displayLevel);
        if (shown && shown->foot)
            ImGui::Text("foot points: %zu (level %d)", shown->foot->vertices.size(), shown->foot->level);
        ImGui::Text("inner MA: %d tris (%d dropped)", layers.innerTriangles, layers.innerDropped);
        ImGui::Text("outer MA: %d tris (%d dropped)", layers.outerTriangles, layers.outerDropped);
        ImGui::Text("inner spheres: conv %d unb %d focal %d cap %d", layers.innerStatus[0], layers.innerStatus[1],
                    layers.innerStatus[2], layers.innerStatus[3]);
        ImGui::Text("outer spheres: conv %d unb %d focal %d cap %d", layers.outerStatus[0], layers.outerStatus[1],
                    layers.outerStatus[2], layers.outerStatus[3]);
        ImGui::Text("eps sampling: %d samples, %d tris, max depth %d", layers.epsSamples, layers.epsTriangles,
                    layers.epsMaxDepth);
        if (shown && shown->axisFromCache) ImGui::TextUnformatted("medial axis from cache");
        if (!opt.hideTimings) ImGui::Text("layer upload %.1f ms", layers.rebuildSeconds * 1000.0);
    }

    // --- camera, export -----------------------------------------------------------------
    if (ImGui::CollapsingHeader("Camera and export", ImGuiTreeNodeFlags_DefaultOpen)) {
        if (ImGui::Button("Save camera")) {
            try {
                camera.save(opt.cameraPath);
                notify("saved camera to " + opt.cameraPath);
            } catch (const std::exception& e) {
                notify(e.what());
            }
        }
        ImGui::SameLine();
        if (ImGui::Button("Load camera")) {
            try {
                camera.load(opt.cameraPath);
                notify("loaded camera from " + opt.cameraPath);
            } catch (const std::exception& e) {
                notify(e.what());
            }
        }
        ImGui::SameLine();
        if (ImGui::Button("Frame (F)")) onKey('F', false);
        if (ImGui::Button("Export OBJ")) exportObj();
        ImGui::SameLine();
        if (ImGui::Button("Screenshot (P)")) wantsScreenshot = true;
        ImGui::TextDisabled("drag: orbit, right/middle: pan, wheel: zoom");
        ImGui::TextDisabled("F frame, R reset, arrows orbit, U hide panel");
        if (!status.empty()) ImGui::TextWrapped("%s", status.c_str());
    }
    ImGui::PopItemWidth();
    ImGui::End();
}

}  // namespace explorer
