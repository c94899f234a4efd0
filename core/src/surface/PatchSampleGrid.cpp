#include "medialoop/surface/PatchSampleGrid.h"
#include "medialoop/base/Parameters.h"
#include "medialoop/base/Errors.h"
#include "medialoop/surface/Tessellation.h"

#include <tbb/parallel_for.h>

#include <limits>

namespace medialoop {

PatchSampleGrid buildPatchSampleGrid(const LimitSurface& surface, int level, const ProgressCallback& progress,
                                     const CancelToken* cancel) {
    checkRange(kStartLevel, level);
    PatchSampleGrid g;
    g.level = level;
    tessellateDomain(level, g.uv, g.triangles);
    g.vertexTriangles.assign(g.uv.size(), {});
    for (int t = 0; t < int(g.triangles.size()); ++t)
        for (int v : g.triangles[t]) g.vertexTriangles[v].push_back(t);
    const int K = surface.numPatches();
    g.positions.assign(K, {});
    StageProgress stage("start values", K, progress, cancel);
    tbb::parallel_for(0, K, [&](int k) {
        auto& pos = g.positions[k];
        pos.resize(g.uv.size());
        for (std::size_t i = 0; i < g.uv.size(); ++i) pos[i] = surface.position(k, g.uv[i].x(), g.uv[i].y());
        stage.step();
    });
    stage.finish();
    return g;
}

int PatchSampleGrid::nearestSample(int patch, const Vec3& q) const {
    const auto& pos = positions[patch];
    int best = 0;
    double bestD = std::numeric_limits<double>::infinity();
    for (int i = 0; i < int(pos.size()); ++i) {
        double d = (pos[i] - q).squaredNorm();
        if (d < bestD) {
            bestD = d;
            best = i;
        }
    }
    return best;
}

}  // namespace medialoop
