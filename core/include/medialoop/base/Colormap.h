#pragma once
// Colour maps shared by the files the CLI writes and the explorer's renderer and legend.
#include "medialoop/base/TriMesh.h"

namespace medialoop {

// Viridis (matplotlib), t in [0, 1] (clamped): degree-6 polynomial fit of the matplotlib
// table, max error < 1/255 per channel.
Vec3 viridis(double t);

// Colour of recursion depth DEPTH out of MAX_DEPTH: dark = coarse, yellow = deep.
Vec3 depthColour(int depth, int maxDepth);

}  // namespace medialoop
