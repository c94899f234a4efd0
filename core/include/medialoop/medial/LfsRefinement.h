#pragma once
// lfs resolved where it is small (issue 21): an a-posteriori estimate of the relative lfs
// error of the MA soups, and local refinement of the foot points where it is too large.
//
// The soups are piecewise linear over the foot triangles, so the lfs they give converges
// like h^2: with lfs_h from spacing h and lfs_2h from every other foot point (the level-l/2
// tessellation's vertices are level-l ones, so its soup costs no sphere),
//   eta(x) = |lfs_2h(x) - lfs_h(x)| / (3 lfs_h(x))
// estimates the relative error of lfs_h (Richardson; measured ratios of successive errors on
// a thin ridge: +20 %, +6 %, 0 % at l = 4, 8, 16). Every foot triangle at a point whose
// estimate exceeds the target is split 1-to-4 at its edge midpoints (new foot points, spheres
// grown from an endpoint's); the children's soup triangles are added to the soups (a union:
// the distance can only drop towards the finer soup's) and their points estimated again from
// the soups before and after (ratio 2); then the children above the target, and so on. Cost
// follows the points above the target, not a patch or a uniform level.
#include "medialoop/medial/MedialAxis.h"

namespace medialoop {

struct LfsRefinementOptions {
    double target = 0.02;   // eta to reach on every patch
    int maxRounds = 4;      // each splits the triangles still at a point above the target
    MedialSphereOptions spheres;
};

struct LfsRefinement {
    double eta = 0;                       // largest latest estimate over the points, after refinement
    double etaBefore = 0;                 // the same over the uniform soups
    std::vector<int> patchLevel;          // per patch: the finest foot level its soup triangles reach
    std::vector<double> patchEta;         // per patch: its final estimate
    long addedFootPoints = 0;
    int rounds = 0;
    long pointsEstimated = 0;             // points the estimate was taken at (outside the EV corners)
};

// Estimates eta on FOOT's soups in AXIS and refines them in place (FOOT: a uniform tessellation
// at a level l >= 2, optionally graded, with SPHERES its spheres; for odd l the coarser level
// is l/P, P its smallest prime factor, and the estimate divides by P^2 - 1). Points in the corner
// sub-patches of singular EVs (parameter weight above 1 - 2/l) are left out: there lfs -> 0 and
// the eps-sampling guarantees nothing within delta anyway. Deterministic; parallel over patches.
LfsRefinement refineLfs(const LimitSurface& surface, const PatchBvh& bvh, const Tessellation& foot,
                        const MedialSpheres& spheres, MedialAxis& axis, const LfsRefinementOptions& options,
                        const ProgressCallback& progress = {}, const CancelToken* cancel = nullptr);

}  // namespace medialoop
