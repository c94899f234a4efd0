#pragma once
// The two medial-axis triangle soups that inherit the foot-point tessellation's triangles
// (seed ch. 3.3); LfsOracle.h measures lfs over them.
#include "medialoop/medial/MedialSpheres.h"

#include <vector>

namespace medialoop {

struct MedialSoup {
    std::vector<Vec3> points;     // medial points, one per foot point
    std::vector<double> radii;
    std::vector<Tri> triangles;   // triangles of the tessellation whose three spheres are bounded
    int droppedTriangles = 0;     // left out because a vertex is an unbounded sphere
};

struct MedialAxis {
    MedialSoup inner, outer;
};

MedialAxis buildMedialAxis(const Tessellation& foot, const MedialSpheres& spheres);

}  // namespace medialoop
