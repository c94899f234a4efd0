#pragma once
// A ball centred on a sub-patch that contains all of it (seed ch. 3.4, Fig. 3.4): the centre
// is the level-l' sample whose farthest other sample is nearest; the radius is the true
// farthest distance, found by Newton on the interior and on each edge.
#include "medialoop/surface/LimitSurface.h"

namespace medialoop {

struct EnclosingSphere {
    Vec2 centreUV = Vec2::Zero();
    Vec3 centre = Vec3::Zero();
    double radius = 0;
};

// Sub-triangle A, B, C of patch PATCH's (u, v) domain, sampled at LEVEL for the centre.
EnclosingSphere enclosingSphere(const LimitSurface& surface, int patch, const Vec2& a, const Vec2& b, const Vec2& c,
                                int level, double tauMesh);

}  // namespace medialoop
