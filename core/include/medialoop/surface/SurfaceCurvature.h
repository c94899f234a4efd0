#pragma once
// Curvature of the limit surface from the evaluator's first and second derivatives: the
// shape operator I^-1 II of the patch parametrisation at one point. Signs are those of the
// outward normal (du x dv): a convex part (a sphere seen from outside) has positive mean and
// principal curvatures, a saddle negative Gaussian curvature.
#include "medialoop/surface/PatchEvaluator.h"
#include "medialoop/surface/Tessellation.h"

#include <vector>

namespace medialoop {

struct SurfaceCurvature {
    double gaussian = 0;  // k1 k2 = det II / det I
    double mean = 0;      // (k1 + k2) / 2
    double kMin = 0, kMax = 0;  // principal curvatures, kMin <= kMax
    // False where the tangent plane degenerates (du x dv = 0, e.g. the exact evaluator at an
    // extraordinary vertex): the values are 0 there.
    bool valid = false;
};

SurfaceCurvature curvatureAt(const SurfacePoint& sp);

// Per vertex of T, from the derivatives stored with each sample (no re-evaluation).
std::vector<SurfaceCurvature> tessellationCurvature(const Tessellation& t);

}  // namespace medialoop
