#include "medialoop/surface/SurfaceCurvature.h"

#include <cmath>

namespace medialoop {

SurfaceCurvature curvatureAt(const SurfacePoint& sp) {
    SurfaceCurvature c;
    const Vec3 cross = sp.du.cross(sp.dv);
    const double len = cross.norm();
    const double E = sp.du.dot(sp.du), F = sp.du.dot(sp.dv), G = sp.dv.dot(sp.dv);
    const double detI = E * G - F * F;
    // A tangent plane degenerate to rounding (relative to the tangents' size) has no curvature.
    if (!(len > 1e-12 * (E + G)) || !(detI > 0) || !std::isfinite(detI)) return c;
    const Vec3 n = cross / len;
    // II with the sign flipped so that bending away from the outward normal is positive.
    const double L = -sp.duu.dot(n), M = -sp.duv.dot(n), N = -sp.dvv.dot(n);
    c.gaussian = (L * N - M * M) / detI;
    c.mean = (E * N - 2 * F * M + G * L) / (2 * detI);
    const double disc = std::sqrt(std::max(0.0, c.mean * c.mean - c.gaussian));
    c.kMin = c.mean - disc;
    c.kMax = c.mean + disc;
    c.valid = std::isfinite(c.gaussian) && std::isfinite(c.mean);
    if (!c.valid) c = SurfaceCurvature{};
    return c;
}

std::vector<SurfaceCurvature> tessellationCurvature(const Tessellation& t) {
    std::vector<SurfaceCurvature> out;
    out.reserve(t.vertices.size());
    for (const SurfaceSample& s : t.vertices) out.push_back(curvatureAt(s.geom));
    return out;
}

}  // namespace medialoop
