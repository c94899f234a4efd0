#pragma once
// A proof that a point set Q on the limit surface is an eps-sample: every surface point p
// outside the delta-disks of the singular extraordinary vertices has d(p, Q) < eps lfs(p),
// whatever produced Q (the remesh's Delaunay refinement, a renderer's tessellation rates).
//
// G(p) = d(p, Q) - eps lfs(p) is (1 + eps)-Lipschitz (both terms are distances, lfs being the
// oracle's distance to the MA soups), so certifiedMaximum (CoveringRadius.h) bounds sup G on a
// sub-patch from a grid of G values, the cells' covering radii and their sag. Each patch's
// (u, v) domain is split 1-to-4 until every sub-patch is certified (sup G < 0), lies within
// delta of a singular EV (excluded, as in EpsSampling), shows a point with G >= 0 (a
// violation: Q is not an eps-sample there) or reaches the depth cap (undecided).
#include "medialoop/medial/LfsOracle.h"
#include "medialoop/sampling/CoveringRadius.h"
#include "medialoop/surface/LimitSurface.h"

#include <vector>

namespace medialoop {

struct EpsCertificateOptions {
    double eps = 0.5;
    double singularRadius = 0;  // delta (absolute; 0: 1000 tau_mesh)
    int tolExp = 6;             // tau_mesh = D 10^-m
    CertifiedMaxOptions cover{4, 2, 0};  // per sub-patch: a level-4 grid, 2 extra splits of a cell
    int maxDepth = 12;          // 1-to-4 splits of a patch's domain before a sub-patch is undecided
};

// Where the proof failed: the point of largest G found on the sub-patch (a violation when
// G >= 0), and the sub-patch's size, so that a caller can refine Q around it.
struct EpsCertificateFailure {
    int patch = 0;
    Vec3 p = Vec3::Zero();
    double g = 0;       // G(p) = d(p, Q) - eps lfs(p)
    double lfs = 0;     // lfs(p)
    bool violation = false;
};

struct EpsCertificate {
    double eps = 0, singularRadius = 0;
    long subPatchesCertified = 0, subPatchesExcluded = 0;
    long violations = 0, undecided = 0;   // failing sub-patches
    long evaluations = 0;                 // of G
    std::vector<EpsCertificateFailure> failures;  // patch order, then the order of the split
    bool certified() const { return failures.empty(); }
};

// POINTS: Q (on the limit surface). Deterministic for any thread count.
EpsCertificate certifyEpsSample(const LimitSurface& surface, const LfsOracle& lfs, const std::vector<Vec3>& points,
                                const EpsCertificateOptions& options, const ProgressCallback& progress = {},
                                const CancelToken* cancel = nullptr);

}  // namespace medialoop
