#include "medialoop/base/Colormap.h"

#include <algorithm>

namespace medialoop {

Vec3 viridis(double t) {
    t = std::clamp(t, 0.0, 1.0);
    // Polynomial fit of viridis by Matt Zucker (CC0, shadertoy WlfXRN).
    const Vec3 c0(0.2777273272234177, 0.005407344544966578, 0.3340998053353061);
    const Vec3 c1(0.1050930431085774, 1.404613529898575, 1.384590162594685);
    const Vec3 c2(-0.3308618287255563, 0.214847559468213, 0.09509516302823659);
    const Vec3 c3(-4.634230498983486, -5.799100973351585, -19.33244095627987);
    const Vec3 c4(6.228269936347081, 14.17993336680509, 56.69055260068105);
    const Vec3 c5(4.776384997670288, -13.74514537774601, -65.35303263337234);
    const Vec3 c6(-5.435455855934631, 4.645852612178535, 26.3124352495832);
    const Vec3 c = c0 + t * (c1 + t * (c2 + t * (c3 + t * (c4 + t * (c5 + t * c6)))));
    return c.cwiseMax(0.0).cwiseMin(1.0);
}

Vec3 depthColour(int depth, int maxDepth) { return viridis(maxDepth > 0 ? double(depth) / maxDepth : 0.0); }

}  // namespace medialoop
