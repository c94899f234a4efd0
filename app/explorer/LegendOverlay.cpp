#include "LegendOverlay.h"

#include <imgui.h>

#include <algorithm>

namespace explorer {

namespace {

ImU32 rgb(const glm::vec3& c, float a = 1.0f) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, a)); }

std::string heading(const Legend& l) { return l.units.empty() ? l.title : l.title + " [" + l.units + "]"; }

// Height of one legend's block at text line height LINE.
float blockHeight(const Legend& l, float line, float barH) {
    float h = line;  // title
    if (!l.note.empty()) return h + line;
    if (l.hasBar()) h += barH + 2 + line;
    if (!l.swatches.empty()) h += line * float(l.swatches.size());
    return h;
}

}  // namespace

void appendUnique(std::vector<Legend>& out, const std::vector<Legend>& more) {
    for (const Legend& l : more) {
        const bool seen = std::any_of(out.begin(), out.end(), [&](const Legend& o) { return heading(o) == heading(l); });
        if (!seen) out.push_back(l);
    }
}

float drawLegendOverlay(const std::vector<Legend>& legends, float x0, float x1, float top) {
    if (legends.empty()) return 0;
    ImDrawList* dl = ImGui::GetForegroundDrawList();
    const float pad = 6.0f, line = ImGui::GetTextLineHeight() + 2.0f, barH = 12.0f;
    // As wide as the widest text, at least a readable bar, at most the viewport less a margin.
    float textW = 150.0f;
    for (const Legend& l : legends) {
        textW = std::max(textW, ImGui::CalcTextSize(heading(l).c_str()).x);
        if (!l.note.empty()) textW = std::max(textW, ImGui::CalcTextSize(l.note.c_str()).x);
        for (const auto& s : l.swatches) textW = std::max(textW, 16.0f + ImGui::CalcTextSize(s.second.c_str()).x);
        if (l.hasBar())
            textW = std::max(textW, ImGui::CalcTextSize((l.lo + "  " + l.mid + "  " + l.hi).c_str()).x + 12.0f);
    }
    const float w = std::min(textW + 2 * pad, std::max(60.0f, x1 - x0 - 2 * pad));
    float h = pad;
    for (const Legend& l : legends) h += blockHeight(l, line, barH) + pad;
    const float right = x1 - pad, left = right - w;
    dl->PushClipRect(ImVec2(std::max(x0, left - 1), top), ImVec2(x1, top + h + 2 * pad), true);
    dl->AddRectFilled(ImVec2(left, top + pad), ImVec2(right, top + pad + h), IM_COL32(255, 255, 255, 225), 3.0f);
    dl->AddRect(ImVec2(left, top + pad), ImVec2(right, top + pad + h), IM_COL32(90, 90, 90, 255), 3.0f);
    const ImU32 ink = IM_COL32(20, 20, 20, 255);
    float y = top + 2 * pad;
    const float bx = left + pad, bw = w - 2 * pad;
    for (const Legend& l : legends) {
        dl->AddText(ImVec2(bx, y), ink, heading(l).c_str());
        y += line;
        if (!l.note.empty()) {
            dl->AddText(ImVec2(bx, y), IM_COL32(110, 110, 110, 255), l.note.c_str());
            y += line + pad;
            continue;
        }
        if (l.hasBar()) {
            const int n = 48;
            for (int i = 0; i < n; ++i) {
                const ImU32 a = rgb(l.map(float(i) / float(n))), b = rgb(l.map(float(i + 1) / float(n)));
                dl->AddRectFilledMultiColor(ImVec2(bx + bw * float(i) / float(n), y),
                                            ImVec2(bx + bw * float(i + 1) / float(n), y + barH), a, b, b, a);
            }
            dl->AddRect(ImVec2(bx, y), ImVec2(bx + bw, y + barH), IM_COL32(60, 60, 60, 255));
            y += barH + 2;
            dl->AddText(ImVec2(bx, y), ink, l.lo.c_str());
            const float mw = ImGui::CalcTextSize(l.mid.c_str()).x, hw = ImGui::CalcTextSize(l.hi.c_str()).x;
            dl->AddText(ImVec2(bx + 0.5f * (bw - mw), y), ink, l.mid.c_str());
            dl->AddText(ImVec2(bx + bw - hw, y), ink, l.hi.c_str());
            y += line;
        }
        for (const auto& [c, text] : l.swatches) {
            const float cy = y + 0.5f * line;
            dl->AddCircleFilled(ImVec2(bx + 5, cy), 5.0f, rgb(c));
            dl->AddCircle(ImVec2(bx + 5, cy), 5.0f, IM_COL32(60, 60, 60, 255));
            dl->AddText(ImVec2(bx + 16, y), ink, text.c_str());
            y += line;
        }
        y += pad;
    }
    dl->PopClipRect();
    return h + pad;
}

}  // namespace explorer
