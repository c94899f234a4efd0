#include "medialoop/sampling/EpsSizeEstimate.h"
#include "medialoop/base/Errors.h"
#include "medialoop/base/Geometry.h"
#include "medialoop/base/Parameters.h"
#include "medialoop/mesh/ExtraordinaryVertices.h"
#include "medialoop/surface/Tessellation.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace medialoop {
namespace {

// Triangles per unit of area / (eps lfs)^2, calibrated against computeEpsSampling (foot level
// 3): with 30, estimate / sampling was 1.39, 1.27, 1.28 (cuboid, eps 0.5, 0.2, 0.1), 1.71,
// 1.16 (torus 24x12, 0.5, 0.2), 0.96, 0.99 (eight400, 0.5, 0.25), 1.19, 1.20 (hand480, 0.5,
// 0.25); 25 centres them. tests/axis/test_eps_size_estimate.cpp keeps them within 2x.
constexpr double kTrianglesPerUnit = 25.0;
// The tight criterion (docs/EPS_CRITERION.md) needs about this many times fewer triangles than
// the seed's at the same eps: measured 8.7-10.2 on eight400 and hand480, 4.0-5.7 on the torus
// 24x12 (eps 1, 0.5, 0.25); 8 keeps both within the factor 2 of the tests.
constexpr double kTightGain = 8.0;

// About 20000 estimate triangles in all: enough to resolve lfs per patch, fast to query.
int estimateLevel(int patches) {
    return std::clamp(int(std::lround(std::sqrt(20000.0 / std::max(patches, 1)))), 2, 8);
}

std::vector<Vec3> singularLimitPoints(const LimitSurface& s) {
    std::vector<Vec3> out;
    for (int k = 0; k < s.numPatches(); ++k)
        for (const Vec3& p : singularCornerPoints(s, k)) out.push_back(p);
    return out;
}

}  // namespace

long epsSubTriangleBudget(double estimate) {
    const double budget = std::max(16 * estimate, 2e5);
    return budget < 1e18 ? long(budget) : long(1e18);
}

double estimateEpsTriangles(const LimitSurface& s, const LfsOracle& lfs, const EpsSamplingOptions& o,
                            const CancelToken* cancel) {
    checkEps(o.eps);
    const Tessellation t = tessellate(s, estimateLevel(s.numPatches()), {}, cancel);
    std::vector<Vec3> points(t.vertices.size());
    for (std::size_t i = 0; i < points.size(); ++i) points[i] = t.vertices[i].geom.p;
    std::vector<double> vertexLfs(points.size());
    tbb::parallel_for(std::size_t(0), points.size(), [&](std::size_t i) {
        if (cancel && cancel->cancelled()) return;
        vertexLfs[i] = lfs.lfs(points[i]);
    });
    if (cancel && cancel->cancelled()) throw Cancelled();

    const double tau = tauMesh(s.diameter(), o.tolExp);
    const double delta = singularRadius(o, s.diameter());
    const std::vector<Vec3> singular = singularLimitPoints(s);
    // The radius a sub-triangle must get down to at X: eps lfs / 3 (seed), but no smaller than the
    // sampling goes (sub-triangles thinner than tau are dropped; inside a delta-disk a
    // sub-triangle stops once its ball fits in the disk).
    auto radiusAt = [&](const Vec3& x, double l) {
        // Seed: r <= eps lfs / 3; tight: the same count divided by kTightGain (r scaled by its root).
        double r = o.eps * l / 3 * (o.criterion == EpsCriterion::Tight ? std::sqrt(kTightGain) : 1.0);
        for (const Vec3& p : singular)
            if ((x - p).norm() < delta) r = std::max(r, 0.5 * delta);
        return std::max(r, tau);
    };
    // area / (eps lfs)^2 = area / (3 r)^2, with r floored as above.
    double total = 0;
    for (const Tri& tri : t.triangles) {
        const Vec3 &a = points[tri[0]], &b = points[tri[1]], &c = points[tri[2]];
        const double area = 0.5 * (b - a).cross(c - a).norm();
        double inverseSquare = 0;  // mean of 1 / (3 r)^2 over the corners
        for (int i : tri) inverseSquare += 1.0 / (9 * std::pow(radiusAt(points[i], vertexLfs[i]), 2)) / 3;
        total += area * inverseSquare;
    }
    return std::max(kTrianglesPerUnit * total, double(s.numPatches()));
}

}  // namespace medialoop
