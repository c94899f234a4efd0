#pragma once
// Independent check of an eps-sampling (seed ch. 5): at every vertex p of a finer uniform
// tessellation, the ratio d(p, Q) / lfs(p) must stay below eps.
#include "medialoop/sampling/EpsSampling.h"

namespace medialoop {

struct EpsAnalysis {
    int analysisLevel = 0;
    std::vector<Vec3> points;
    std::vector<double> distance, lfs, ratio;  // per analysis vertex
    std::vector<bool> excluded;                // per analysis vertex: within delta of a singular EV
    double maxRatio = 0;
    double q50 = 0, q90 = 0, q99 = 0;
    long violations = 0;  // vertices with d(p, Q) >= eps lfs(p), outside the delta-disks
    // Vertices within eps.singularRadius of a singular extraordinary vertex, where the sampling
    // guarantees nothing (EpsSampling.h): their ratio is kept but not counted as a violation.
    long excludedWithinDelta = 0;
    double violationFraction = 0;
};

EpsAnalysis analyzeEpsSampling(const LimitSurface& surface, const EpsSampling& eps, const LfsOracle& lfs,
                               int analysisLevel, const ProgressCallback& progress = {},
                               const CancelToken* cancel = nullptr);

// RMSE over PROBES of (lfs_a - lfs_b) / D (seed Fig. 5.4).
double lfsRmse(const LfsOracle& a, const LfsOracle& b, const std::vector<Vec3>& probes, double D);

}  // namespace medialoop
