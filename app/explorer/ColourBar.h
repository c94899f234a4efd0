#pragma once
// A colour-map legend for the panel: a bar across the content width with a label under its
// left end, middle and right end. ImGui only; the layers pass their map and labels.
#include <glm/glm.hpp>

#include <functional>
#include <string>

namespace explorer {

// MAP takes t in [0, 1] from left to right.
void colourBar(const std::function<glm::vec3(float)>& map, const std::string& left, const std::string& middle,
               const std::string& right);

}  // namespace explorer
