#pragma once
// The start-value grids of the patches (seed: "secondary tessellation level"): Newton start
// values, the certification bounds, the tessellation pre-check and the enclosing-sphere
// centres. The level is chosen per patch from its size and curvature (seed 7.2.2): the
// coarsest level of the chain l', l'/2, ... whose predicted sag off the grid meets a target
// relative to D, so that memory grows with the patches, not with patches x l'^2.
#include "medialoop/surface/LimitSurface.h"

namespace medialoop {

// The domain tessellation of one level, shared by every patch sampled at that level.
struct SampleDomain {
    int level = 0;
    std::vector<Vec2> uv;
    std::vector<Tri> triangles;                     // local triangles over uv
    std::vector<std::vector<int>> vertexTriangles;  // local vertex -> incident triangles
    std::vector<std::vector<int>> vertexNeighbours;  // local vertex -> the other vertices of those triangles
};

struct PatchSampleGrid {
    int level = 0;                       // l': the finest level, the cap of every patch's level
    std::vector<SampleDomain> domains;   // the levels in use, ascending
    std::vector<int> patchDomain;        // per patch, index into domains
    std::vector<std::vector<Vec3>> positions;  // per patch, per uv of its domain (positions only)

    const SampleDomain& domain(int patch) const { return domains[patchDomain[patch]]; }
    // Index of the sample of PATCH nearest to Q.
    int nearestSample(int patch, const Vec3& q) const;
};

// Target sag of a start grid off its patch, in units of D: a little below what l' = 16 gives
// on the ~400-face meshes of the thesis (measured 6e-5 D on hand480), where the definition
// checks were calibrated; the finer patches of a 50k-face mesh meet it at l' = 4 to 8.
constexpr double kStartGridSagTarget = 5e-5;

// ADAPTIVE false: every patch at LEVEL (the seed's uniform l').
PatchSampleGrid buildPatchSampleGrid(const LimitSurface& surface, int level, const ProgressCallback& progress = {},
                                     const CancelToken* cancel = nullptr, bool adaptive = true);

// The levels a grid of cap LEVEL may use: LEVEL divided by its smallest factor, repeatedly
// (so each divides the next and a coarser grid's vertices are samples of a finer one), ascending.
std::vector<int> startLevelChain(int level);

}  // namespace medialoop
