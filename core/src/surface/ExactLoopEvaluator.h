#pragma once
// Internal: an exact PatchEvaluator for the Loop limit surface of a closed triangle mesh,
// without Gregory end caps (Stam, "Evaluation of Loop subdivision surfaces", SIGGRAPH 98;
// seed ch. 4.2). A regular patch (three corners of valence 6) is the quartic box spline of
// its 12 control points. An irregular face is refined once, locally, so that each of its
// four sub-triangles has at most one extraordinary vertex (EV); a sub-triangle with an EV
// keeps its (N + 6)-point neighbourhood and is subdivided on demand, O(N) per level, until
// (u, v) falls into a regular sub-patch, which is again a box spline. The result is the
// true limit surface up to round-off, however close (u, v) is to the EV.
//
// Exactly at an EV corner (u, v equal to the corner), where the parametrisation is only C1:
//  - the position is the limit-point mask;
//  - du and dv are the limit tangents along the patch's two edges at that corner (the
//    eigenvector masks sum_i cos(2 pi (i - j) / N) r_i of the 1-ring), scaled so that they
//    equal the true derivatives when N = 6. The true parametric derivatives there are zero
//    (N < 6) or unbounded (N > 6); du x dv is the limit normal either way;
//  - the second derivatives are NaN: they do not exist at an EV (parametric second
//    derivatives are unbounded as (u, v) approaches it for every N != 6, and for N = 3 and
//    N >= 7 even the curvature of the surface is), so no finite number would be true.
// Everywhere else every derivative is the true one.
#include "medialoop/surface/PatchEvaluator.h"

#include <memory>

namespace medialoop {

// CONTROL must be a validated closed, oriented manifold triangle mesh.
std::unique_ptr<PatchEvaluator> makeExactLoopEvaluator(const TriMesh& control);

}  // namespace medialoop
