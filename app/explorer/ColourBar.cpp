#include "ColourBar.h"

#include <imgui.h>

#include <algorithm>

namespace explorer {

void colourBar(const std::function<glm::vec3(float)>& map, const std::string& left, const std::string& middle,
               const std::string& right) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 p = ImGui::GetCursorScreenPos();
    const float w = ImGui::GetContentRegionAvail().x, h = 14.0f;
    const int n = 48;
    for (int i = 0; i < n; ++i) {
        const glm::vec3 a = map(float(i) / float(n)), b = map(float(i + 1) / float(n));
        const ImU32 ca = ImGui::ColorConvertFloat4ToU32(ImVec4(a.r, a.g, a.b, 1.0f));
        const ImU32 cb = ImGui::ColorConvertFloat4ToU32(ImVec4(b.r, b.g, b.b, 1.0f));
        dl->AddRectFilledMultiColor(ImVec2(p.x + w * float(i) / float(n), p.y),
                                    ImVec2(p.x + w * float(i + 1) / float(n), p.y + h), ca, cb, cb, ca);
    }
    ImGui::Dummy(ImVec2(w, h));
    const float x0 = ImGui::GetCursorPosX();
    ImGui::TextUnformatted(left.c_str());
    ImGui::SameLine(std::max(x0 + 0.5f * (w - ImGui::CalcTextSize(middle.c_str()).x), 0.0f));
    ImGui::TextUnformatted(middle.c_str());
    ImGui::SameLine(std::max(x0 + w - ImGui::CalcTextSize(right.c_str()).x, 0.0f));
    ImGui::TextUnformatted(right.c_str());
}

}  // namespace explorer
