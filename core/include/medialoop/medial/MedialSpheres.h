#pragma once
// Maximal empty tangent spheres at the foot points of a uniform tessellation (seed ch. 3.2).
#include "medialoop/surface/Tessellation.h"

#include <cstdint>

namespace medialoop {

class PatchBvh;
struct SphereGrowthTrace;  // medial/SphereGrowthTrace.h

enum class SphereStatus : std::uint8_t {
    Converged = 0,     // touches the surface a second time, away from the foot point
    Unbounded = 1,     // outer sphere of a convex region: grows to a half-space
    Focal = 2,         // limited by curvature: second touch point merges with the foot point
    IterationCap = 3,  // search stopped at its iteration budget
    // Limited by a singular extraordinary vertex (valence 3 or >= 7, unbounded curvature;
    // mesh/ExtraordinaryVertices.h): the foot point is the EV or a focal point in the corner
    // sub-patch next to it, where the exact maximal radius tends to 0. The radius is what the
    // search certified (empty up to tau); it is not the limit value.
    Singular = 4,
};
constexpr int kSphereStatusCount = 5;
const char* toString(SphereStatus s);

struct MedialSphere {
    Vec3 centre = Vec3::Zero();
    double radius = 0;
    int touchPatch = -1;  // second touch point
    double touchU = 0, touchV = 0;
    Vec3 touch = Vec3::Zero();
    SphereStatus status = SphereStatus::Converged;
    int iterations = 0;       // radius updates (shrinking) or bisection steps
    int closestPointCalls = 0;
};

enum class RadiusSearch { ShrinkingBall, Bisection };

struct MedialSphereOptions {
    int startLevel = 16;     // l': Newton start values and tessellation pre-check
    int tolExp = 6;          // m: tau_mesh = D * 10^-m
    RadiusSearch search = RadiusSearch::ShrinkingBall;
    // > 0: near focal points the radius is found to this relative accuracy eta_r by minimising
    // the tangent-ball radius over the surface next to the foot point (medial/NearFootBound.h,
    // issue 21). 0: off, the tau test alone (a radius up to 15 % too large near focal points).
    double nearFocalAccuracy = 1e-3;
};

// Sentinel for unbounded outer spheres: radius = factor * D, finite by construction.
constexpr double kUnboundedRadiusFactor = 1e6;

struct MedialSpheres {
    double tauMesh = 0;
    // One entry per tessellation vertex (foot point); inner along -n, outer along +n.
    std::vector<MedialSphere> inner, outer;
};

// Grows both spheres at every foot point; parallel over foot points, deterministic.
MedialSpheres computeMedialSpheres(const LimitSurface& surface, const PatchBvh& bvh, const Tessellation& foot,
                                   const MedialSphereOptions& options, const ProgressCallback& progress = {},
                                   const CancelToken* cancel = nullptr);

// Whether the foot point (PATCH, U, V) lies in the corner sub-patch (parameter distance <= 1/2)
// of a singular extraordinary vertex, and whether it is that vertex.
struct SingularProximity {
    bool nearSingular = false;
    bool atSingular = false;
};
SingularProximity singularProximity(const LimitSurface& surface, int patch, double u, double v);

// One sphere, for tests and the explorer's readout. SIDE = -1 inner, +1 outer. NEIGHBOUR: a
// sphere of the same side at a nearby foot point, whose touch point starts the shrinking ball
// (any converged sphere is valid; the result stays within tau of the medial radius).
// TRACE (optional): also records every step of the search (SphereGrowthTrace.h); the sphere is
// the same with or without it.
MedialSphere growMedialSphere(const LimitSurface& surface, const PatchBvh& bvh, const SurfaceSample& foot, int side,
                              const MedialSphereOptions& options, const MedialSphere* neighbour = nullptr,
                              SphereGrowthTrace* trace = nullptr);

// Foot points per chunk of the parallel sphere search; within a chunk each starts from its
// predecessor's sphere, so the chunks are fixed (not the scheduler's) for reproducible output.
constexpr int kSphereChunk = 16;

}  // namespace medialoop
