#pragma once
// Non-uniform tessellation of the limit surface (seed ch. 6.1): every patch tessellated by
// Bfr::Tessellation with its own inner rate and one rate per control edge, stitched into one
// closed indexed mesh. An edge's rate is given once for the control edge, so both patches
// place the same points on it and the mesh is watertight.
#include "medialoop/surface/Tessellation.h"

#include <array>
#include <cstdint>
#include <map>

namespace medialoop {

struct PatchTessellationRates {
    std::vector<int> inner;                 // per patch: Bfr's inner rate (>= 1)
    std::map<std::uint64_t, int> edge;      // per control edge, by edgeKey(a, b): its rate (>= 1)
    // Rate of patch K's edge J (from corner J to corner J+1), as Bfr's rates[J].
    int edgeRate(const TriMesh& control, int k, int j) const;
};

// Largest rate accepted (Bfr handles more; beyond this a patch has > 10^6 triangles).
constexpr int kMaxTessellationRate = 1024;

// Vertex order: the control vertices first, then the interior points of each control edge in
// order of edge key from the lower vertex up, then each patch's interior points. Throws
// InputError if a rate is outside [1, kMaxTessellationRate] or an edge has no rate.
Tessellation tessellateWithRates(const LimitSurface& surface, const PatchTessellationRates& rates,
                                 const ProgressCallback& progress = {}, const CancelToken* cancel = nullptr);

// The (u, v) points and local triangles of one patch's Bfr tessellation at RATES[0..2] (edges)
// and RATES[3] (inner): what a renderer feeding Bfr gets.
void tessellateDomainWithRates(const std::array<int, 4>& rates, std::vector<Vec2>& uv, std::vector<Tri>& triangles);

}  // namespace medialoop
