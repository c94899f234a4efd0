#pragma once
// The visible layers' legends (Layer::legends) drawn into the 3D view with ImGui's foreground
// draw list: a box at the top right of a viewport, one colour bar (with its range and units)
// or swatch row per legend. Drawn also without the panel, so that P screenshots, --legend
// pictures and batch jobs with "legend": true carry them.
#include "Legend.h"

#include <vector>

namespace explorer {

// Draws LEGENDS in the columns [X0, X1) of the frame, top right, the box at most that wide;
// returns the box's height in pixels (0 if nothing was drawn). Needs an ImGui frame.
float drawLegendOverlay(const std::vector<Legend>& legends, float x0, float x1, float top);

// Legends gathered from several layers, each title once (the two halves of a side-by-side view
// share colour ranges, so their bars are the same).
void appendUnique(std::vector<Legend>& out, const std::vector<Legend>& more);

}  // namespace explorer
