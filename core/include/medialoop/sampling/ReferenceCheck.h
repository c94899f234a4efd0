#pragma once
// The eps-condition of a point set checked against the independent reference lfs
// (medial/ReferenceMedialAxis.h) instead of the pipeline's own: at every reference limit
// point x outside the delta-disks of the singular EVs, d(x, Q) < eps lfs_ref(x). A sampling
// proven against the computed lfs passes this only if that lfs is not above the true one.
#include "medialoop/medial/LfsOracle.h"
#include "medialoop/medial/ReferenceMedialAxis.h"

namespace medialoop {

struct ReferenceCheck {
    int refinements = 0;
    long points = 0;               // reference limit points checked (outside delta)
    long excludedWithinDelta = 0;
    long violations = 0;           // d(x, Q) >= eps lfs_ref(x)
    double ratioMax = 0;           // max d(x, Q) / lfs_ref(x)
    Vec3 worstPoint = Vec3::Zero();
    // The computed lfs against lfs_ref at the same points (when an oracle is given).
    double lfsRatioMax = 0;        // max lfs / lfs_ref
    double lfsRatioQ99 = 0;
    long lfsOverTenPercent = 0;    // points with lfs > 1.1 lfs_ref
    // Per reference point: d(x, Q) / lfs_ref and lfs / lfs_ref (0 where not measured or excluded).
    std::vector<double> ratio, lfsRatio;
    std::vector<char> excluded;
};

// SAMPLES may be empty (then only the lfs comparison is made). DELTA in model units.
ReferenceCheck checkAgainstReference(const ReferenceMedialAxis& ref, const std::vector<Vec3>& samples, double eps,
                                     double delta, const LfsOracle* computed = nullptr,
                                     const CancelToken* cancel = nullptr);

}  // namespace medialoop
