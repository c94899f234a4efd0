// The Gregory-cap footprint (core surface/GregoryFootprint.h) against what Bfr does: Bfr and
// the exact Loop evaluator agree to round-off outside the footprint, and differ measurably
// inside it, in the whole corner sub-triangle of size 2^-a (so the footprint is neither
// smaller nor larger than stated). Also pins the size of Bfr's known mismatch inside the caps
// (docs/EV_STUDY.md, finding 2): its first derivatives are not the derivatives of its own
// positions there.
#include "medialoop/mesh/MeshValidation.h"
#include "medialoop/surface/GregoryFootprint.h"
#include "medialoop/surface/LimitSurface.h"

#include "TestUtil.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

using namespace medialoop;

namespace {

LimitSurface::Options options(LimitSurface::Evaluator evaluator, int approxLevel) {
    LimitSurface::Options o;
    o.evaluator = evaluator;
    o.approxLevelSmooth = approxLevel;
    return o;
}

std::vector<mltest::NamedMesh> meshes() {
    return {{"bipyramid3", mltest::makeBipyramid(3, 4)},
            {"bipyramid5", mltest::makeBipyramid(5, 5)},
            {"bipyramid8", mltest::makeBipyramid(8, 6)},
            {"hand480", loadControlMesh(std::string(MEDIALOOP_ASSETS_DIR) + "/hand480.off").mesh}};
}

Vec2 cornerUV(int c) { return c == 0 ? Vec2(0, 0) : (c == 1 ? Vec2(1, 0) : Vec2(0, 1)); }

// A point of the corner sub-triangle of CAP at barycentric distance T * size from the corner
// (0 < T <= 1), at fraction S (0..1) across it from one leg to the other.
Vec2 inCap(const GregoryCap& cap, double t, double s) {
    const Vec2 c = cornerUV(cap.corner);
    const Vec2 a = c + t * (cap.innerEdgeStart() - c), b = c + t * (cap.innerEdgeEnd() - c);
    return a + s * (b - a);
}

double firstDerivativeError(const SurfacePoint& a, const SurfacePoint& b) {
    return std::max((a.du - b.du).norm(), (a.dv - b.dv).norm());
}

}  // namespace

TEST(GregoryFootprint, CapsAreTheExtraordinaryCorners) {
    const TriMesh mesh = mltest::makeBipyramid(7, 2);
    LimitSurface surface(mesh, options(LimitSurface::Evaluator::Bfr, 3));
    const auto caps = gregoryFootprint(surface, 3);
    ASSERT_EQ(caps.size(), std::size_t(3 * surface.numPatches()));  // every corner is an EV
    for (const GregoryCap& cap : caps) {
        EXPECT_EQ(cap.size, 0.125);
        EXPECT_EQ(cap.vertex, surface.patch(cap.patch).cornerVertex[cap.corner]);
        EXPECT_TRUE(inGregoryFootprint(surface.patch(cap.patch), 3, inCap(cap, 0.99, 0.5).x(), inCap(cap, 0.99, 0.5).y()));
        EXPECT_FALSE(inGregoryFootprint(surface.patch(cap.patch), 3, inCap(cap, 1.01, 0.5).x(), inCap(cap, 1.01, 0.5).y()));
    }
    const auto outline = gregoryFootprintOutline(surface, 3, 8);
    ASSERT_EQ(outline.size(), caps.size());
    for (const auto& line : outline) EXPECT_EQ(line.size(), std::size_t(9));
    EXPECT_EQ(gregoryCapSize(10), std::ldexp(1.0, -10));
}

// Outside: random points of every irregular patch plus points just outside each cap's inner
// edge agree to round-off, so the cap is not larger than the corner triangle of size 2^-a.
// Inside: every cap differs measurably in its outer band (0.55 .. 0.85 of 2^-a from the EV),
// so it is not smaller. (Inside, the derivatives of the two are not comparable as such: the
// Gregory triangle has its own parametrisation; the relative figure printed is for scale.)
TEST(GregoryFootprint, BfrEqualsExactOutsideAndDiffersInside) {
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> U(0, 1);
    for (const auto& [name, mesh] : meshes()) {
        LimitSurface exact(mesh, options(LimitSurface::Evaluator::Exact, 6));
        const double D = exact.diameter();
        for (int a : {1, 2, 4, 6, 8, 10}) {
            LimitSurface bfr(mesh, options(LimitSurface::Evaluator::Bfr, a));
            double worstOutP = 0, worstOut1 = 0, weakestCap = 1e300, worstIn1Rel = 0, worstInP = 0;
            int outside = 0, inside = 0;
            for (int k = 0; k < exact.numPatches(); ++k) {
                const PatchInfo& info = exact.patch(k);
                if (info.regular) continue;
                for (int i = 0; i < 40; ++i) {
                    double u = U(rng), v = U(rng);
                    if (u + v > 1) u = 1 - u, v = 1 - v;
                    if (inGregoryFootprint(info, a, u, v)) continue;
                    const SurfacePoint e = exact.evaluate(k, u, v), b = bfr.evaluate(k, u, v);
                    worstOutP = std::max(worstOutP, (e.p - b.p).norm() / D);
                    worstOut1 = std::max(worstOut1, firstDerivativeError(e, b) / D);
                    ++outside;
                }
            }
            for (const GregoryCap& cap : gregoryFootprint(exact, a)) {
                // Just outside the inner edge (unless another cap is there, as on a = 1 faces).
                for (double s : {0.05, 0.3, 0.5, 0.7, 0.95}) {
                    const Vec2 uv = inCap(cap, 1.0 + 1e-6, s);
                    if (inGregoryFootprint(exact.patch(cap.patch), a, uv.x(), uv.y())) continue;
                    const SurfacePoint e = exact.evaluate(cap.patch, uv.x(), uv.y()),
                                       b = bfr.evaluate(cap.patch, uv.x(), uv.y());
                    worstOutP = std::max(worstOutP, (e.p - b.p).norm() / D);
                    worstOut1 = std::max(worstOut1, firstDerivativeError(e, b) / D);
                    ++outside;
                }
                // Inside, in the cap's outer band, away from its legs.
                double capMax = 0;
                for (double t : {0.55, 0.7, 0.85})
                    for (double s : {0.2, 0.4, 0.6, 0.8}) {
                        const Vec2 uv = inCap(cap, t, s);
                        const SurfacePoint e = exact.evaluate(cap.patch, uv.x(), uv.y()),
                                           b = bfr.evaluate(cap.patch, uv.x(), uv.y());
                        const double d1 = firstDerivativeError(e, b);
                        const double scale = std::max(e.du.norm(), e.dv.norm());
                        capMax = std::max({capMax, (e.p - b.p).norm() / D, d1 / D});
                        worstInP = std::max(worstInP, (e.p - b.p).norm() / D);
                        worstIn1Rel = std::max(worstIn1Rel, d1 / scale);
                        ++inside;
                    }
                weakestCap = std::min(weakestCap, capMax);
            }
            std::printf("[ footprint ] %-10s a=%d outside (%5d pts): position %.1e D, du/dv %.1e D | inside (%5d pts): "
                        "position up to %.1e D, du/dv up to %.1e relative, weakest cap %.1e D\n",
                        name.c_str(), a, outside, worstOutP, worstOut1, inside, worstInP, worstIn1Rel, weakestCap);
            EXPECT_LE(worstOutP, 1e-9) << name << " a=" << a;
            EXPECT_LE(worstOut1, 1e-9) << name << " a=" << a;
            EXPECT_GE(weakestCap, 1e-9) << name << " a=" << a;
        }
    }
}

// The known Bfr defect the EV study found (docs/EV_STUDY.md, finding 2): inside an end cap
// Bfr's first derivatives are not the derivatives of its own positions, so tangent planes
// there are tilted against the surface Bfr reports. Outside the caps they are (central
// differences, step 1e-6: truncation and round-off ~1e-9 relative). Pins the size per level.
TEST(GregoryFootprint, BfrDerivativesInsideCapsMissTheirPositions) {
    const double h = 1e-6;
    for (const auto& [name, mesh] : meshes()) {
        for (int a : {2, 4, 6}) {
            LimitSurface bfr(mesh, options(LimitSurface::Evaluator::Bfr, a));
            double inside = 0, outside = 0;
            auto mismatch = [&](int k, const Vec2& uv) {
                const SurfacePoint s = bfr.evaluate(k, uv.x(), uv.y());
                const Vec3 du = (bfr.position(k, uv.x() + h, uv.y()) - bfr.position(k, uv.x() - h, uv.y())) / (2 * h);
                const Vec3 dv = (bfr.position(k, uv.x(), uv.y() + h) - bfr.position(k, uv.x(), uv.y() - h)) / (2 * h);
                return std::max((s.du - du).norm() / s.du.norm(), (s.dv - dv).norm() / s.dv.norm());
            };
            for (const GregoryCap& cap : gregoryFootprint(bfr, a)) {
                for (double t : {0.3, 0.5, 0.7})
                    for (double s : {0.3, 0.5, 0.7}) inside = std::max(inside, mismatch(cap.patch, inCap(cap, t, s)));
                // Twice the cap size out, on the same patch: an exact box-spline sub-patch.
                const Vec2 out = inCap(cap, 2.5, 0.5);
                if (out.x() > h && out.y() > h && out.x() + out.y() < 1 - h &&
                    !inGregoryFootprint(bfr.patch(cap.patch), a, out.x(), out.y()))
                    outside = std::max(outside, mismatch(cap.patch, out));
            }
            std::printf("[ Bfr du vs FD of its positions ] %-10s a=%d: inside caps up to %.1e, outside %.1e (relative)\n",
                        name.c_str(), a, inside, outside);
            EXPECT_LE(outside, 1e-6) << name << " a=" << a;
            EXPECT_GE(inside, 1e-2) << name << " a=" << a << ": the cap mismatch is gone (fixed upstream?)";
            EXPECT_LE(inside, 0.2) << name << " a=" << a;
        }
    }
}
