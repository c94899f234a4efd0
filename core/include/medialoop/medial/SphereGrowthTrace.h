#pragma once
// A replay of one medial sphere's radius search (seed ch. 3.2), step by step, for teaching:
// every ball the shrinking ball or the bisection tested, and the surface point that showed it
// was not empty. Plain data, filled by growMedialSphere (medial/MedialSpheres.h) when asked
// for one; the search itself is the same with or without it.
#include "medialoop/medial/MedialSpheres.h"

#include <vector>

namespace medialoop {

// Where the search's first upper bound on the radius came from.
enum class GrowthStart : std::uint8_t {
    PatchHull,   // Eq. (3.11): the patches around the foot point lie in a tangent ball
    Fallback,    // no such bound: D inside, 10 D outside
    Curvature,   // the normal curvature towards the centre, 1/k, is smaller
    Neighbour,   // a neighbouring sphere's touch point (shrinking ball only, seed 7.2.2)
};
const char* toString(GrowthStart s);

// One tested ball B(centre, radius), centre = foot + radius * direction.
struct SphereGrowthStep {
    Vec3 centre = Vec3::Zero();
    double radius = 0;
    // A surface point inside B(centre, radius - tau) was found: the ball is not empty. It is
    // the point that forces the shrink (the next tangent ball passes through it, or, for the
    // bisection, the radius becomes the new upper bound).
    bool hit = false;
    int patch = -1;
    double u = 0, v = 0;
    Vec3 point = Vec3::Zero();
    // Bisection only: the bracket [lower, upper] of the medial radius after this step.
    double lower = 0, upper = 0;
};

struct SphereGrowthTrace {
    RadiusSearch search = RadiusSearch::ShrinkingBall;
    int side = -1;                       // -1 inner, +1 outer
    Vec3 foot = Vec3::Zero();            // p
    Vec3 direction = Vec3::Zero();       // d: the unit normal towards the centres
    double tau = 0;                      // tau_mesh, the certification's tolerance
    double diameter = 0;                 // D
    double initialRadius = 0;            // the first ball's radius (shrinking) or bracket top (bisection)
    GrowthStart start = GrowthStart::PatchHull;
    std::vector<SphereGrowthStep> steps;  // in the order tested
    // Near a focal point (MedialSphereOptions::nearFocalAccuracy): the search's last ball
    // contained a surface point next to the foot point by less than tau, and the tangent ball
    // through it (radius nearFootRadius, touching at nearFootPoint) became the result.
    bool nearFootBound = false;
    double nearFootRadius = 0;
    Vec3 nearFootPoint = Vec3::Zero();
    // The sphere found: growMedialSphere's return value (final touch points: the foot point
    // and result.touch).
    MedialSphere result;
};

}  // namespace medialoop
