#pragma once
// Foot points graded toward singular extraordinary vertices (valence 3 or >= 7, unbounded
// curvature; mesh/ExtraordinaryVertices.h). There the maximal tangent balls shrink to radius
// 0 as the foot point approaches the EV, so one uniform foot triangle at the EV spans from
// the medial sheet to the EV in a single long flap: the soups would show a spike whose shape
// no sphere certifies. Grading inserts rings of foot points at parameter distances
// h 2^-1, ..., h 2^-RINGS from the EV (h = 1/l, the uniform spacing) along every foot edge
// at the EV, and re-triangulates each EV corner triangle as a fan of trapezoid strips, so
// the soups follow the spheres toward the EV ring by ring.
#include "medialoop/surface/Tessellation.h"

namespace medialoop {

// Appends the ring samples to FOOT (vertex ids of the uniform tessellation are kept; new
// samples follow them, in the order of the graded corner triangles) and replaces each corner
// triangle at a singular EV by its strips. The result stays a closed, consistently oriented
// mesh: a ring sample on a foot edge is shared by both triangles of that edge. RINGS = 0 or a
// mesh without singular EVs returns FOOT unchanged. Needs l >= 2 (at l = 1 a foot triangle can
// have several singular corners; it is returned unchanged).
Tessellation gradeTowardSingularVertices(const LimitSurface& surface, Tessellation foot, int rings,
                                         const CancelToken* cancel = nullptr);

// The control vertices whose Loop curvature is unbounded (valence 3 or >= 7), in vertex order.
std::vector<int> singularVertices(const LimitSurface& surface);

}  // namespace medialoop
