#pragma once
// What a layer's colours mean (Layer::legends): a colour bar over a range with its units, or
// a list of marker swatches. Data only; LegendOverlay.h draws it into the 3D view (window and
// pictures), SliceView's SVG writes its own.
#include <glm/glm.hpp>

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace explorer {

struct Legend {
    std::string title;  // "lfs(exact) - lfs(Bfr)", "inner MA: sphere status"
    std::string units;  // "D", "D^-2", "" (shown after the title in brackets)
    // A colour bar: MAP over t in [0, 1] left to right with labels at the ends and middle.
    std::function<glm::vec3(float)> map;
    std::string lo, mid, hi;
    // Or (and) swatches: a colour and its meaning.
    std::vector<std::pair<glm::vec3, std::string>> swatches;
    // Why the colouring shows nothing yet ("display lfs not computed yet"); then no bar.
    std::string note;

    bool hasBar() const { return bool(map) && note.empty(); }
};

}  // namespace explorer
