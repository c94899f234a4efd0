#pragma once
// How big an eps-sampling will be, before it is computed: a sub-triangle is accepted once its
// enclosing ball has r <= eps lfs / 3 (Eq. 3.13), and its parent's ball did not, so the
// accepted sub-triangles have radii in (eps lfs / 6, eps lfs / 3] and their number is about
// the integral of dA / (eps lfs)^2 times a constant: it grows as eps^-2. The estimate
// integrates lfs over a coarse uniform tessellation, with the same floors as the sampling
// (the delta-disks around singular EVs, the tau_mesh cut-off), so that a user asking for
// eps = 1e-6 is told "~10^13 triangles" in a second instead of waiting for hours. The tight
// criterion's count is the seed's divided by a measured gain (EpsSizeEstimate.cpp).
#include "medialoop/sampling/EpsSampling.h"

namespace medialoop {

// Above this many triangles the CLI refuses an eps-sampling (or a --triangles budget) unless
// --force is given: the sampling takes about 50 µs per triangle on two cores (hand480 at
// eps = 0.25: 418k triangles in 30 s), so the limit is a run of about two minutes.
inline constexpr double kEpsTriangleLimit = 2e6;

// The sub-triangles an eps-sampling estimated at ESTIMATE triangles may test before it is
// stopped (EpsSamplingOptions::maxSubTriangles): it tests about 1.2 per triangle it outputs
// and the estimate is within 2x, so 16x the estimate (at least 2e5, a few seconds) only stops
// a recursion that lfs near 0 sends to its depth cap, which the estimate's coarse
// tessellation cannot see.
long epsSubTriangleBudget(double estimate);

// The expected number of triangles of computeEpsSampling(SURFACE, LFS, OPTIONS), within a
// factor of about 2 (tests/axis/test_eps_size_estimate.cpp); never below one per patch. May
// be +inf (eps = 1e-300). Checks CANCEL.
double estimateEpsTriangles(const LimitSurface& surface, const LfsOracle& lfs, const EpsSamplingOptions& options,
                            const CancelToken* cancel = nullptr);

}  // namespace medialoop
