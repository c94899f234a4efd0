#pragma once
// Closest point on one patch to a query point (seed ch. 3.2 "Closest-point query"):
// Newton on f = |S(u,v) - q|^2 with the full Hessian, Gauss-Newton / Levenberg-Marquardt /
// steepest-descent fallbacks, Brent line search on overshoot, and a 1D Newton along the
// nearest edge of T when the iteration leaves the domain.
#include "medialoop/surface/PatchSampleGrid.h"

#include <cstdint>

namespace medialoop {

enum class ClosestPointStop : std::uint8_t {
    Converged,      // tangential residual below tau_mesh
    Boundary,       // minimum on the domain boundary (1D refinement finished)
    Stalled,        // 100 steps without progress beyond tau_mesh
    NoImprovement,  // Brent could not improve a step
    IterationCap,   // 500 steps
    EarlyExit,      // found a point closer than ClosestPointOptions::stopBelow
};
const char* toString(ClosestPointStop s);

struct ClosestPointOptions {
    double tauMesh = 1e-6;
    double tauUV = 1e-9;
    int maxIterations = 500;
    double stopBelow = -1;  // > 0: return as soon as an iterate is closer than this
    // > 1: also start from up to this many grid samples that are local minima of the
    // distance (shallow valleys a single start from the nearest sample can miss).
    int multiStart = 1;
};

struct PatchPoint {
    int patch = -1;
    double u = 0, v = 0;
    Vec3 p = Vec3::Zero();
    double distance = 0;
    ClosestPointStop stop = ClosestPointStop::Converged;
    int iterations = 0;
};

PatchPoint closestPointOnPatch(const LimitSurface& surface, const PatchSampleGrid& grid, int patch, const Vec3& q,
                               const ClosestPointOptions& options);

}  // namespace medialoop
