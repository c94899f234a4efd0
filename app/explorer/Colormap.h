#pragma once
// Colour maps and palettes shared by the GPU (as a 256-texel texture) and the UI legend.
#include <glm/glm.hpp>
#include <array>

namespace explorer {

// core's viridis (base/Colormap.h) in GPU floats, t in [0, 1] (clamped).
glm::vec3 viridis(float t);
const std::array<glm::vec3, 256>& viridisLut();

// Distinct colours for patches: golden-ratio hue walk at fixed saturation/value.
glm::vec3 categorical(int i);

// Colour of a control vertex by valence: 6 (regular) grey, 3 red, 4 orange, 5 green,
// 7 cyan, 8 blue, 9+ brown: none is a status marker's yellow (focal) or magenta (singular).
glm::vec3 valenceColor(int valence);

// Colour of a medial sphere's status (medialoop::SphereStatus as int): converged grey,
// unbounded light blue, focal yellow, iteration cap purple, singular magenta.
glm::vec3 sphereStatusColor(int status);

// Recursion depth D of MAX_DEPTH: discrete steps of viridis (depth 0 dark purple).
glm::vec3 depthColor(int d, int maxDepth);

glm::vec3 hsvToRgb(float h, float s, float v);

// Diverging map for signed values, t in [-1, 1] (clamped): blue (-1) through near-white (0)
// to red (+1), symmetric, so that equal magnitudes of either sign look equally strong.
glm::vec3 diverging(float t);

}  // namespace explorer
