#include "medialoop/medial/RadiusSensitivity.h"

#include <algorithm>
#include <cmath>

namespace medialoop {

double radiusGradient(const MedialSphere& m, const SurfaceSample& foot, int side) {
    if (m.status != SphereStatus::Converged) return 0.0;
    const Vec3 n = foot.geom.normal() * double(side), w = m.touch - foot.geom.p;
    return (w - m.radius * n).norm() / std::max(std::abs(n.dot(w)), 1e-300);
}

}  // namespace medialoop
