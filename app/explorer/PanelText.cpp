#include "PanelText.h"

#include <cstdarg>
#include <cstdio>
#include <sstream>
#include <vector>

namespace explorer {

std::string elideMiddle(const std::string& text, float width) {
    if (ImGui::CalcTextSize(text.c_str()).x <= width) return text;
    const std::string dots = "...";
    // Keep more of the end: a path's file name matters most.
    std::size_t keep = text.size();
    while (keep > 0) {
        --keep;
        const std::size_t head = keep / 3, tail = keep - head;
        const std::string s = text.substr(0, head) + dots + text.substr(text.size() - tail);
        if (ImGui::CalcTextSize(s.c_str()).x <= width) return s;
    }
    return dots;
}

namespace {
void showText(const std::string& s, const ImVec4* color) {
    if (color) ImGui::PushStyleColor(ImGuiCol_Text, *color);
    ImGui::TextUnformatted(s.c_str());
    if (color) ImGui::PopStyleColor();
}
}  // namespace

void textLine(const std::string& text, const ImVec4* color) {
    const float width = ImGui::GetContentRegionAvail().x;
    const std::string shown = elideMiddle(text, width);
    showText(shown, color);
    if (shown != text && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text.c_str());
}

void textWrapped(const std::string& text, const ImVec4* color) {
    const float width = ImGui::GetContentRegionAvail().x;
    std::istringstream words(text);
    std::vector<std::string> lines;
    std::string word, line;
    bool shortened = false;
    const float space = ImGui::CalcTextSize(" ").x;
    while (words >> word) {
        const std::string w = elideMiddle(word, width);
        shortened |= w != word;
        if (line.empty()) {
            line = w;
        } else if (ImGui::CalcTextSize(line.c_str()).x + space + ImGui::CalcTextSize(w.c_str()).x <= width) {
            line += " " + w;
        } else {
            lines.push_back(line);
            line = w;
        }
    }
    if (!line.empty()) lines.push_back(line);
    ImGui::BeginGroup();
    for (const std::string& l : lines) showText(l, color);
    ImGui::EndGroup();
    if (shortened && ImGui::IsItemHovered()) {
        ImGui::BeginTooltip();
        ImGui::PushTextWrapPos(ImGui::GetFontSize() * 40.0f);
        ImGui::TextUnformatted(text.c_str());
        ImGui::PopTextWrapPos();
        ImGui::EndTooltip();
    }
}

std::string format(const char* fmt, ...) {
    char buf[1024];
    va_list args;
    va_start(args, fmt);
    std::vsnprintf(buf, sizeof buf, fmt, args);
    va_end(args);
    return buf;
}

}  // namespace explorer
