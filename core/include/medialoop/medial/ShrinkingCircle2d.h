#pragma once
// The seed's SAMPLING2D baseline (ch. 5.2.3, Fig. 5.11; after [OMW16]): medial points of a
// closed planar polyline as centres of inscribed circles of its vertices, by the shrinking
// ball of Ma et al. (2012) in 2D: at each vertex the circle tangent to the polyline (normal:
// the bisector of its two edges, toward the inside) shrinks until no other vertex lies in it.
// Brute-force nearest vertices: meant for the ~10^3 points of a cross-section.
#include "medialoop/base/TriMesh.h"

#include <vector>

namespace medialoop {

struct MedialCircle2d {
    Vec2 centre = Vec2::Zero();
    double radius = 0;
    int iterations = 0;
};

// One inscribed circle per vertex of the closed polyline POLYGON (either orientation; the
// inside is taken from its signed area). Stops when the radius changes by less than TAU.
// Throws InputError for fewer than 3 vertices or a zero-area polygon.
std::vector<MedialCircle2d> shrinkingCircles2d(const std::vector<Vec2>& polygon, double tau);

}  // namespace medialoop
