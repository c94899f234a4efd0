#pragma once
// Per-patch tessellation rates from the local feature size (seed ch. 6.1): one Bfr inner
// rate per patch and one rate per control edge (the larger of its two patches' rates, so
// both place the same points on it), such that the vertices of the resulting tessellation
// form an eps-sample.
//
// Why the rate gives an eps-sample: every facet of the tessellation is a sub-patch whose
// corners are vertices, so a facet that passes EpsSampling's test is eps-covered by its own
// corners: with the tight criterion (the default) sup over the facet of d(p, corners) -
// eps lfs(p) < 0, certified (CoveringRadius.h, docs/EPS_CRITERION.md); failing that, or with
// the seed's criterion, its enclosing ball B(c, r) satisfies lfs(c) > 3r/eps (seed Eq. 3.13:
// every point x of the facet is within 2r of a corner and lfs(x) >= lfs(c) - r, so
// d(x, Q) <= 2r < eps lfs(x) for eps <= 1). RateSource::MinLfs certifies exactly that on every
// facet of the final tessellation, raising a patch's rate until all its facets pass;
// RateSource::MeanLfs is the renderer's cheap rule (one rate from the mean lfs, uncertified)
// and may violate the condition where lfs varies over a patch.
#include "medialoop/medial/LfsOracle.h"
#include "medialoop/sampling/EpsSampling.h"
#include "medialoop/surface/RateTessellation.h"

namespace medialoop {

enum class RateSource { MinLfs, MeanLfs };

struct TessellationRateOptions {
    double eps = 0.5;
    RateSource from = RateSource::MinLfs;
    EpsCriterion criterion = EpsCriterion::Tight;  // the facets' test (MinLfs)
    CertifiedMaxOptions cover;                     // the tight criterion's certified maximisation
    int probeLevel = 4;     // lfs probes per patch: the vertices of a level-4 tessellation
    int centreLevel = 8;    // sampling of a facet for its enclosing-ball centre (EnclosingSphere)
    int tolExp = 6;         // tau_mesh = D 10^-m
    int maxRate = 256;      // patches still failing at this rate are counted, not refined further
    // delta (absolute; 0: 1000 tau_mesh): facets whose ball lies within delta of a singular
    // extraordinary vertex are left unproven, as in EpsSampling (no finite sampling exists there).
    double singularRadius = 0;
};

struct PatchRateInfo {
    int rate = 1;                 // inner rate
    std::array<int, 3> edges{};   // rates of edges 0, 1, 2 (corner j to j+1)
    double lfsMin = 0, lfsMean = 0;  // over the probes
    double patchRadius = 0;       // enclosing radius of the whole patch
};

struct TessellationRates {
    double eps = 0;
    RateSource from = RateSource::MinLfs;
    PatchTessellationRates rates;    // what Bfr is fed
    std::vector<PatchRateInfo> patches;
    int rounds = 0;                  // certification rounds (MinLfs)
    long facetsCertified = 0;        // facets of the final tessellation passing the criterion
    long facetsUnprovenWithinDelta = 0;
    long facetsFailingAtRateCap = 0; // patches at maxRate with facets still failing
    double singularRadius = 0;       // delta used
};

const char* toString(RateSource s);

TessellationRates computeTessellationRates(const LimitSurface& surface, const LfsOracle& lfs,
                                           const TessellationRateOptions& options, const ProgressCallback& progress = {},
                                           const CancelToken* cancel = nullptr);

}  // namespace medialoop
