#pragma once
// The level-l' tessellation of every patch (seed: "secondary tessellation level"): start
// values for Newton, the tessellation pre-check, and the enclosing-sphere centres.
#include "medialoop/surface/LimitSurface.h"

namespace medialoop {

struct PatchSampleGrid {
    int level = 0;
    std::vector<Vec2> uv;                       // shared by all patches (Bfr uniform tessellation)
    std::vector<Tri> triangles;                 // local triangles over uv
    std::vector<std::vector<int>> vertexTriangles;  // local vertex -> incident triangles
    std::vector<std::vector<Vec3>> positions;   // per patch, per uv

    // Index of the sample of PATCH nearest to Q.
    int nearestSample(int patch, const Vec3& q) const;
};

PatchSampleGrid buildPatchSampleGrid(const LimitSurface& surface, int level, const ProgressCallback& progress = {},
                                     const CancelToken* cancel = nullptr);

}  // namespace medialoop
