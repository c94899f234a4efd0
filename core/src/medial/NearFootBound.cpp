#include "medial/NearFootBound.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace medialoop {
namespace {

constexpr int kCompassHalvings = 8;

// R(q) of the tangent ball at P through Q, +inf where Q cannot bound it (behind the plane,
// or too close to P for its height to carry any digits).
double tangentRadius(const Vec3& p, const Vec3& d, const Vec3& q, double minSeparation2) {
    const Vec3 w = q - p;
    const double n2 = w.squaredNorm(), h = d.dot(w);
    if (!(n2 > minSeparation2) || !(h > 0)) return std::numeric_limits<double>::infinity();
    return n2 / (2 * h);
}

bool inDomain(double u, double v) { return u >= 0 && v >= 0 && u + v <= 1; }

}  // namespace

double nearFootReach(double radius, double tau, double eta) { return std::sqrt(2 * radius * tau / eta); }

NearFootBound nearFootRadiusBound(const LimitSurface& surface, const PatchBvh& bvh, const SurfaceSample& foot,
                                  const Vec3& d, double reach, bool atVertex) {
    const Vec3& p = foot.geom.p;
    NearFootBound best;
    best.radius = std::numeric_limits<double>::infinity();
    const double minSep2 = std::pow(1e-2 * reach, 2), reach2 = reach * reach;
    double bestStep = 0;  // the compass step that goes with the best point's seed
    auto consider = [&](int k, double u, double v, const Vec3& q, double step) {
        if ((q - p).squaredNorm() > reach2) return;
        const double R = tangentRadius(p, d, q, minSep2);
        if (R < best.radius) {
            best.radius = R;
            best.at.patch = k, best.at.u = u, best.at.v = v, best.at.p = q;
            bestStep = step;
        }
    };
    // Seeds: the start samples within the reach (already evaluated), and points at 0.3, 0.6
    // and 0.9 of the reach around the foot point in six directions of each patch at it.
    const PatchSampleGrid& g = bvh.grid();
    for (const auto& [lb, k] : bvh.candidates(p, reach)) {
        if (lb > reach) continue;
        const SampleDomain& dom = g.domain(k);
        for (std::size_t i = 0; i < dom.uv.size(); ++i) consider(k, dom.uv[i].x(), dom.uv[i].y(), g.positions[k][i], 0.5 / dom.level);
    }
    auto seedAround = [&](int k, double u0, double v0, const SurfacePoint& at) {
        const double su = at.du.norm(), sv = at.dv.norm();
        if (!(su > 0 && sv > 0)) return;
        if (atVertex) {
            // At an EV R has no smooth minimum (its limit depends on the direction, and the
            // smallest is at the EV itself): a fixed pattern of rings and directions instead of
            // a descent, so that the bound does not depend on round-off.
            for (const double f : {0.05, 0.1, 0.2, 0.35, 0.5, 0.7, 0.9})
                for (int j = 0; j < 12; ++j) {
                    const double t = j * 3.14159265358979323846 / 6;
                    const double u = u0 + f * reach * std::cos(t) / su, v = v0 + f * reach * std::sin(t) / sv;
                    if (inDomain(u, v)) consider(k, u, v, surface.position(k, u, v), 0.0);
                }
            return;
        }
        for (const double f : {0.3, 0.6, 0.9}) {
            const double hu = f * reach / su, hv = f * reach / sv;
            for (const auto& [a, b] : {std::pair{1.0, 0.0}, {-1.0, 0.0}, {0.0, 1.0}, {0.0, -1.0}, {1.0, -1.0}, {-1.0, 1.0}}) {
                const double u = u0 + a * hu, v = v0 + b * hv;
                if (inDomain(u, v)) consider(k, u, v, surface.position(k, u, v), 0.15 * std::min(hu, hv) / f);
            }
        }
    };
    seedAround(foot.patch, foot.u, foot.v, foot.geom);
    // A foot point on a patch edge or corner (an EV's neighbourhood is all its patches) is
    // seeded in the other patches at it too, from their sample nearest to it.
    const bool onEdge = foot.u == 0 || foot.v == 0 || foot.u + foot.v == 1;
    if (onEdge)
        for (const auto& [lb, k] : bvh.candidates(p, reach)) {
            if (lb > 0 || k == foot.patch) continue;
            const Vec2 c = g.domain(k).uv[std::size_t(g.nearestSample(k, p))];
            const SurfacePoint at = surface.evaluate(k, c.x(), c.y());
            if ((at.p - p).norm() < 1e-9 * reach + 1e-12) seedAround(k, c.x(), c.y(), at);
        }
    if (best.at.patch < 0 || atVertex) return best;
    // Compass descent of R from the best seed on its patch (R is smooth away from P).
    const int k = best.at.patch;
    double h = bestStep;
    for (int it = 0; it < kCompassHalvings; ++it, h *= 0.5) {
        // Until no neighbour improves at this step (capped): a converged descent ends at the
        // same local minimum whatever the round-off, so that the radius stays continuous.
        for (int tries = 0; tries < 64; ++tries) {
            const double u = best.at.u, v = best.at.v, r = best.radius;
            for (const auto& [du, dv] : {std::pair{h, 0.0}, {-h, 0.0}, {0.0, h}, {0.0, -h}})
                if (inDomain(u + du, v + dv)) consider(k, u + du, v + dv, surface.position(k, u + du, v + dv), h);
            if (!(best.radius < r)) break;
        }
    }
    // A minimum on the rim of the reach is a point the tau test bounds already (to eta), one on
    // the inner rim (the excluded 1e-2 reach) a curvature that grows without bound; where the
    // descent stops on either depends on round-off: only an interior minimum counts, so that
    // the radius stays a continuous function of the surface.
    const double at = (best.at.p - p).norm();
    if (at > 0.8 * reach || at < 2e-2 * reach) best.radius = std::numeric_limits<double>::infinity();
    return best;
}

}  // namespace medialoop
