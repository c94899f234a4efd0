#pragma once
// Internal: the medial radius near a focal point, to a relative accuracy.
//
// The shrinking ball accepts a ball when no surface point lies deeper than tau inside it. A
// point q at distance s from the foot point P, whose own tangent ball R(q) = |q-P|^2 / (2 <d, q-P>)
// is smaller than the radius r, lies only about s^2 (r - R) / (2 r R) inside: near the foot
// point no absolute tau sees it, and near focal points (r close to a curvature radius nearby)
// the radius comes out up to 15 % too large (issue 21: 0.0358 D where the empty ball is 0.0311 D,
// from a point 4.3e-4 D away, 4e-7 D inside). Beyond the reach S = sqrt(2 r tau / eta) the
// tau test bounds the relative error by eta; within it, R(q) is minimised directly over the
// surface (seeded by the start samples within S and three rings of points around the foot
// point in every patch at it, then a converged compass descent from the best; at an EV a fixed
// pattern of rings), which is well conditioned: R(q) comes from positions, not from a depth.
#include "medialoop/surface/PatchBvh.h"
#include "medialoop/surface/Tessellation.h"

namespace medialoop {

struct NearFootBound {
    double radius = 0;  // min R(q) over the surface within the reach (+inf if no q bounds it)
    SurfaceHit at;      // the minimiser
};

// Relative accuracy of a medial radius: the default eta_r.
constexpr double kRadiusRelativeAccuracy = 1e-3;

double nearFootReach(double radius, double tau, double eta = kRadiusRelativeAccuracy);

// Min of R(q) along unit D over surface points q with reach / 100 < |q - FOOT| <= REACH,
// where it is an interior local minimum (+inf otherwise). AT_VERTEX: the foot point is an EV
// (a fixed sampling pattern over its patches instead of the descent).
NearFootBound nearFootRadiusBound(const LimitSurface& surface, const PatchBvh& bvh, const SurfaceSample& foot,
                                  const Vec3& d, double reach, bool atVertex);

}  // namespace medialoop
