#pragma once
// Where OpenSubdiv's Bfr does not evaluate the Loop limit surface: the Gregory end caps.
//
// Bfr represents an irregular Loop face by a quadtree of sub-patches. With approximation
// level a (LimitSurface::Options::approxLevelSmooth) it refines only the corner child at
// each extraordinary (valence != 6) corner, a times; every other leaf is an exact quartic
// box-spline sub-patch, and the leaf left at the extraordinary corner -- the corner
// sub-triangle of parameter size 2^-a -- is a Gregory triangle that only approximates the
// surface. So the footprint of the caps in a face's (u, v) triangle is, at every
// extraordinary corner c, {(u, v) : 1 - b_c(u, v) < 2^-a} with b_c the barycentric
// coordinate of c (corner 0: u + v < 2^-a). tests/test_gregory_footprint.cpp checks this
// against the exact evaluator: equal outside to round-off, different inside.
#include "medialoop/surface/LimitSurface.h"

#include <vector>

namespace medialoop {

// One Gregory end cap: the corner sub-triangle of PATCH at CORNER (0, 1, 2 as in
// LimitSurface::evaluate), with legs of parameter length SIZE along the patch's two edges.
struct GregoryCap {
    int patch = -1;
    int corner = 0;
    int vertex = -1;  // the control vertex at that corner (the EV)
    double size = 1;
    // The cap's inner edge, where it meets Bfr's exact sub-patches: from the point SIZE along
    // the edge to the next corner, to the point SIZE along the edge to the previous one.
    Vec2 innerEdgeStart() const;
    Vec2 innerEdgeEnd() const;
};

// Parameter size of Bfr's end caps at approximation level APPROX_LEVEL: 2^-a. LimitSurface
// takes a in kApproxLevel (1..10, base/Parameters.h), the range the tests verify.
double gregoryCapSize(int approxLevel);

// Every end cap of SURFACE's patches at APPROX_LEVEL, by patch then corner. Depends on the
// topology only, so it is the same for either evaluator (an Exact surface has no caps of its
// own; this says where a Bfr surface of the same mesh would have them).
std::vector<GregoryCap> gregoryFootprint(const LimitSurface& surface, int approxLevel);

// True if (u, v) of PATCH lies in one of its end caps at APPROX_LEVEL (strictly inside or on
// the inner edge).
bool inGregoryFootprint(const PatchInfo& patch, int approxLevel, double u, double v);

// The outline of the footprint on the surface: each cap's inner edge evaluated at
// SAMPLES + 1 points. Around an EV the n inner edges of its faces close into one ring.
std::vector<std::vector<Vec3>> gregoryFootprintOutline(const LimitSurface& surface, int approxLevel,
                                                       int samples = 16);

}  // namespace medialoop
