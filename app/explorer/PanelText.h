#pragma once
// Panel text that keeps the layout: long texts wrap at word boundaries and a word wider than
// the panel (a path) is shortened in the middle, with the full text in a tooltip, instead of
// being cut off at the panel's edge or broken mid-word.
#include <imgui.h>

#include <string>

namespace explorer {

// TEXT shortened to at most WIDTH pixels: its start and end with "..." between them.
std::string elideMiddle(const std::string& text, float width);

// One line: TEXT, shortened to the available width; the tooltip shows it whole.
void textLine(const std::string& text, const ImVec4* color = nullptr);

// TEXT wrapped at spaces within the available width; words wider than it are shortened
// (tooltip: the whole text).
void textWrapped(const std::string& text, const ImVec4* color = nullptr);

// printf-style std::string, for the two functions above.
std::string format(const char* fmt, ...) IM_FMTARGS(1);

}  // namespace explorer
