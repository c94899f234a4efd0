#pragma once
// Internal: whether two triangles of a complex cross, the pair test of
// medialMeshSelfIntersections, shared with the simplification, which refuses a contraction that
// would make two triangles cross.
#include "medialoop/base/TriMesh.h"

#include <array>

namespace medialoop {

// Triangles with vertex ids IA, IB at PA, PB meet other than in their shared vertices or shared
// edge (exact predicates).
bool trianglesCross(const Tri& ia, const std::array<Vec3, 3>& pa, const Tri& ib, const std::array<Vec3, 3>& pb);

}  // namespace medialoop
