#pragma once
// The medial spheres checked against their definition on a dense sampling of the limit
// surface, independently of the sphere search: a maximal empty ball holds no surface point, so
// no dense sample may lie inside it by more than the tolerance. A necessary check, cheap enough
// for the large meshes (a kd-tree over the samples; one nearest-sample query per sphere), where
// the tests' full definition check is too costly.
#include "medialoop/base/Progress.h"
#include "medialoop/medial/MedialSpheres.h"

namespace medialoop {

struct SphereEmptinessReport {
    int denseLevel = 0;
    long densePoints = 0;
    long spheresChecked = 0;        // bounded spheres, both sides
    double worstPenetration = 0;    // max over spheres of (radius - distance to the nearest sample) / D
    long penetrating = 0;           // spheres with a sample deeper inside than TOLERANCE
    double tolerance = 0;           // in units of D
};

// Dense samples: the limit surface's uniform tessellation at DENSE_LEVEL (positions only).
SphereEmptinessReport checkSphereEmptiness(const LimitSurface& surface, const MedialSpheres& spheres, int denseLevel,
                                           double tolerance, const ProgressCallback& progress = {},
                                           const CancelToken* cancel = nullptr);

}  // namespace medialoop
