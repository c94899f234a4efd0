#pragma once
// Constrained Delaunay triangulation of one patch's samples in its (u, v) domain, with the
// samples on the boundary of T joined by constrained edges (seed ch. 3.5).
#include "medialoop/base/TriMesh.h"

namespace medialoop {

// UV: the samples (exact dyadic coordinates); BOUNDARY: for each edge of T, the indices of
// its samples in order from corner j to corner j+1 (corners included). Returns triangles
// over sample indices, counter-clockwise in (u, v).
std::vector<Tri> triangulatePatchSamples(const std::vector<Vec2>& uv, const std::array<std::vector<int>, 3>& boundary);

}  // namespace medialoop
