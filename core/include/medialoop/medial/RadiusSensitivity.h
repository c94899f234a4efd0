#pragma once
// How strongly a medial radius reacts to an error in its second touch point (seed ch. 5.1.1,
// Eq. 5.2): with p the foot point, n the unit normal toward the centre and q the second touch
// point, R = |q - p|^2 / (2 |n . (q - p)|) and grad_q R = (q - p - R n) / (n . (q - p)). A
// closest-point error e in q moves R by up to |grad_q R| e: near the foot point and the
// tangent plane (a large sphere whose second touch is close to p) the gain is large.
#include "medialoop/medial/MedialSpheres.h"

namespace medialoop {

// |grad_q R| for sphere M grown at FOOT on SIDE (-1 inner, +1 outer); 0 unless M converged
// (a focal, singular or unbounded sphere has no second touch point that limits it).
double radiusGradient(const MedialSphere& m, const SurfaceSample& foot, int side);

}  // namespace medialoop
