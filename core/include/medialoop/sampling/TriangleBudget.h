#pragma once
// A triangle budget instead of eps: the largest eps in (0, 1] whose eps-sampling
// triangulates into at most N triangles.
#include "medialoop/sampling/EpsSampling.h"

#include <utility>
#include <vector>

namespace medialoop {

struct TriangleBudgetFit {
    EpsSampling sampling;                         // the one chosen (its eps is the fitted eps)
    std::vector<std::pair<double, long>> probes;  // (eps, triangles) of every sampling tried
};

// OPTIONS.eps is ignored. Throws InputError when eps = 1 already exceeds TARGET.
TriangleBudgetFit fitTriangleBudget(const LimitSurface& surface, const LfsOracle& lfs, long target,
                                    EpsSamplingOptions options, const ProgressCallback& progress = {},
                                    const CancelToken* cancel = nullptr);

// The uniform tessellation level whose F l^2 triangles come nearest TARGET (at least 1).
int uniformLevelForTriangles(int controlFaces, long target);

}  // namespace medialoop
