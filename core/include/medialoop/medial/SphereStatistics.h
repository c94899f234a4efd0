#pragma once
// Sphere statuses broken down by where the foot point lies: in the corner sub-patch of an
// extraordinary vertex (barycentric weight >= 1/2 of that corner), by the corner's valence,
// or away from every EV. The figures say whether focal and singular spheres gather at EVs
// of the valences whose Loop curvature is unbounded (mesh/ExtraordinaryVertices.h).
#include "medialoop/medial/MedialSpheres.h"

#include <array>
#include <map>

namespace medialoop {

using StatusCounts = std::array<int, kSphereStatusCount>;

struct StatusByValence {
    StatusCounts awayFromEvs{};
    std::map<int, StatusCounts> nearEvOfValence;  // valence -> counts
};

StatusByValence statusByCornerValence(const LimitSurface& surface, const Tessellation& foot,
                                      const std::vector<MedialSphere>& spheres);

}  // namespace medialoop
