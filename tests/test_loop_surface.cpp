// The Loop limit surface (LimitSurface, through OpenSubdiv Bfr) against facts derived
// independently of OpenSubdiv: Loop's limit-point mask, a hand-written Loop subdivision
// step, finite differences of the evaluated positions, and continuity across patch edges.
#include "TestUtil.h"

#include "medialoop/surface/LimitSurface.h"
#include "medialoop/mesh/MeshValidation.h"
#include "medialoop/mesh/ShapeGenerators.h"

#include <gtest/gtest.h>

#include <cstdio>

using namespace medialoop;
using namespace mltest;

namespace {

LimitSurface::Options surfaceOptions(int approxLevel = 6) {
    LimitSurface::Options o;
    o.approxLevelSmooth = approxLevel;
    return o;
}

// Closed meshes whose vertex valences cover 3..9 (bipyramid apexes) plus the regular torus,
// the cuboid (valences 4 and 6), an icosahedron (valence 5) and a decimated CGAL mesh.
std::vector<NamedMesh> limitMaskMeshes() {
    std::vector<NamedMesh> out;
    for (int n = 3; n <= 9; ++n) out.push_back({"bipyramid" + std::to_string(n), makeBipyramid(n, 100 + n)});
    out.push_back({"torus", makeTorus(3, 1, 12, 8)});
    out.push_back({"cuboid", makeCuboid(2, 1, 1)});
    out.push_back({"icosahedron", makeIcosphere(0)});
    out.push_back({"hand480", loadControlMesh(asset("hand480.off")).mesh});
    return out;
}

// The patch evaluates the limit point of each of its corner vertices: the Loop limit mask.
TEST(LoopLimitSurface, CornerPositionsEqualLimitMask) {
    std::set<int> valencesSeen;
    for (const auto& [name, mesh] : limitMaskMeshes()) {
        SCOPED_TRACE(name);
        LimitSurface surface(mesh, surfaceOptions());
        const double D = surface.diameter();
        const std::vector<Vec3> lim = limitPoints(mesh);
        const std::vector<int> val = valences(mesh);
        double maxErr = 0, minMove = 1e300;
        for (int f = 0; f < surface.numPatches(); ++f)
            for (int i = 0; i < 3; ++i) {
                const int v = mesh.faces[f][i];
                const Vec2 uv = cornerUV(i);
                const Vec3 p = surface.position(f, uv.x(), uv.y());
                const double err = (p - lim[v]).norm();
                EXPECT_LE(err, 1e-12 * D) << "face " << f << " corner " << i << " valence " << val[v];
                maxErr = std::max(maxErr, err);
                // The mask is not the identity: the limit point is well away from the control point.
                minMove = std::min(minMove, (lim[v] - mesh.points[v]).norm());
                valencesSeen.insert(val[v]);
            }
        EXPECT_GT(minMove, 1e-6 * D);
        std::printf("[ limit mask ] %-12s max |Bfr corner - limit mask| = %.2e D\n", name.c_str(), maxErr / D);
    }
    for (int n = 3; n <= 9; ++n) EXPECT_TRUE(valencesSeen.count(n)) << "valence " << n << " not covered";
}

// Regular patches are the quartic box spline: also at the full-rank evaluation
// SurfacePoint, the corner position is the limit mask.
TEST(LoopLimitSurface, FullEvaluationMatchesPositionOnly) {
    const TriMesh mesh = makeBipyramid(7, 3);
    LimitSurface surface(mesh, surfaceOptions());
    for (int f = 0; f < surface.numPatches(); ++f)
        for (const Vec2& uv : {Vec2(0.2, 0.3), Vec2(0, 0), Vec2(0.5, 0.5), Vec2(0.1, 0)}) {
            const SurfacePoint sp = surface.evaluate(f, uv.x(), uv.y());
            EXPECT_LE((sp.p - surface.position(f, uv.x(), uv.y())).norm(), 1e-14 * surface.diameter());
        }
}

struct StepErrors {
    double regular = 0, irregular = 0;
    int regularCount = 0, irregularCount = 0;
};

// Limit positions of every vertex of REFINED (by the limit mask on the refined mesh) against
// the coarse surface at the vertex's coarse (patch, u, v).
StepErrors compareRefined(const LimitSurface& coarse, const Refined& refined) {
    StepErrors e;
    const std::vector<Vec3> lim = limitPoints(refined.mesh);
    const std::vector<CoarseParam> param = refined.vertexParam();
    for (std::size_t v = 0; v < lim.size(); ++v) {
        const CoarseParam& q = param[v];
        const double err = (coarse.position(q.patch, q.uv.x(), q.uv.y()) - lim[v]).norm() / coarse.diameter();
        if (coarse.patch(q.patch).regular) {
            e.regular = std::max(e.regular, err);
            ++e.regularCount;
        } else {
            e.irregular = std::max(e.irregular, err);
            ++e.irregularCount;
        }
    }
    return e;
}

// One hand-written Loop step: every refined vertex's limit position (its own limit mask on
// the refined mesh) lies on the coarse limit surface at its known (patch, u, v). These
// points are corners of level-1 sub-patches, which Bfr evaluates exactly at every
// approximation level, regular or not.
TEST(LoopLimitSurface, OneLoopStepLiesOnCoarseSurface) {
    std::vector<NamedMesh> meshes = {{"torus", makeTorus(3, 1, 10, 6)},
                                     {"cuboid", makeCuboid(2, 1, 1)},
                                     {"bipyramid5", makeBipyramid(5, 7)},
                                     {"bipyramid9", makeBipyramid(9, 8)},
                                     {"hand480", loadControlMesh(asset("hand480.off")).mesh}};
    for (const auto& [name, mesh] : meshes) {
        SCOPED_TRACE(name);
        const Refined refined = loopStep(unrefined(mesh));
        for (int level : {2, 4, 6, 8}) {
            LimitSurface coarse(mesh, surfaceOptions(level));
            const StepErrors e = compareRefined(coarse, refined);
            EXPECT_EQ(e.regularCount + e.irregularCount, int(refined.mesh.points.size()));
            EXPECT_LE(e.regular, 1e-12) << "approx level " << level;
            EXPECT_LE(e.irregular, 1e-12) << "approx level " << level;
            std::printf("[ one step ] %-10s approx %d: regular %.2e D (%d), irregular %.2e D (%d)\n", name.c_str(),
                        level, e.regular, e.regularCount, e.irregular, e.irregularCount);
        }
    }
}

// Several hand-written Loop steps put refined vertices at dyadic (u, v) finer than Bfr's
// approximation level near extraordinary vertices, where Bfr evaluates a Gregory end cap
// rather than the exact limit surface. The deviation must shrink as approxLevelSmooth grows
// and vanish (to round-off) once the level reaches the number of steps; regular patches
// are exact throughout.
TEST(LoopLimitSurface, IrregularPatchErrorShrinksWithApproxLevel) {
    const int steps = 6;
    for (const auto& [name, mesh] :
         std::vector<NamedMesh>{{"bipyramid5", makeBipyramid(5, 11)}, {"cuboid", makeCuboid(2, 1, 1)}}) {
        SCOPED_TRACE(name);
        Refined refined = unrefined(mesh);
        for (int s = 0; s < steps; ++s) refined = loopStep(refined);
        std::vector<double> err;
        for (int level : {2, 3, 4, 5, 6, 8}) {
            LimitSurface coarse(mesh, surfaceOptions(level));
            const StepErrors e = compareRefined(coarse, refined);
            EXPECT_LE(e.regular, 1e-12) << "approx level " << level;
            err.push_back(e.irregular);
            std::printf("[ %d steps ] %-10s approx %d: regular %.2e D (%d), irregular %.2e D (%d)\n", steps,
                        name.c_str(), level, e.regular, e.regularCount, e.irregular, e.irregularCount);
        }
        // Levels 2..5 < steps: Gregory error, decreasing with the level.
        for (std::size_t i = 0; i + 1 < 4; ++i) EXPECT_LT(err[i + 1], err[i]) << "level index " << i;
        EXPECT_GT(err[0], 1e-6);
        EXPECT_LE(err[0], 1e-2);  // a few per cent of D at the coarsest level: still an approximation
        // Levels >= steps: the refined vertices are sub-patch corners, exact to round-off.
        EXPECT_LE(err[4], 1e-12);
        EXPECT_LE(err[5], 1e-12);
    }
}

// Random (u, v) well inside the triangle: away from the patch boundary and from the
// Gregory end caps at extraordinary corners.
std::vector<Vec2> interiorSamples(std::mt19937& rng, int count, double margin) {
    std::uniform_real_distribution<double> U(0, 1);
    std::vector<Vec2> out;
    while (int(out.size()) < count) {
        double u = U(rng), v = U(rng);
        if (u >= margin && v >= margin && 1 - u - v >= margin) out.emplace_back(u, v);
    }
    return out;
}

TEST(LoopLimitSurface, DerivativesMatchFiniteDifferences) {
    std::mt19937 rng(42);
    const double h = 1e-4;
    for (const auto& [name, mesh] :
         std::vector<NamedMesh>{{"torus", makeTorus(3, 1, 10, 6)},
                                {"cuboid", makeCuboid(2, 1, 1)},
                                {"bipyramid7", makeBipyramid(7, 5)},
                                {"hand480", loadControlMesh(asset("hand480.off")).mesh}}) {
        SCOPED_TRACE(name);
        LimitSurface surface(mesh, surfaceOptions());
        double worst1 = 0, worst2 = 0;
        int regular = 0, irregular = 0;
        for (int f = 0; f < surface.numPatches(); f += std::max(1, surface.numPatches() / 40)) {
            (surface.patch(f).regular ? regular : irregular)++;
            for (const Vec2& uv : interiorSamples(rng, 4, 0.1)) {
                const double u = uv.x(), v = uv.y();
                const SurfacePoint s = surface.evaluate(f, u, v);
                const SurfacePoint su0 = surface.evaluate(f, u - h, v), su1 = surface.evaluate(f, u + h, v);
                const SurfacePoint sv0 = surface.evaluate(f, u, v - h), sv1 = surface.evaluate(f, u, v + h);
                const Vec3 du = (su1.p - su0.p) / (2 * h), dv = (sv1.p - sv0.p) / (2 * h);
                const Vec3 duu = (su1.du - su0.du) / (2 * h), dvv = (sv1.dv - sv0.dv) / (2 * h);
                const Vec3 duv1 = (sv1.du - sv0.du) / (2 * h), duv2 = (su1.dv - su0.dv) / (2 * h);
                // Relative to the size of the derivative, with a floor at the first-derivative
                // scale so that a vanishing second derivative does not demand absolute zero.
                const double s1 = std::max(s.du.norm(), s.dv.norm());
                auto rel = [&](const Vec3& fd, const Vec3& exact, double floor) {
                    return (fd - exact).norm() / std::max(exact.norm(), floor);
                };
                const double e1 = std::max(rel(du, s.du, s1), rel(dv, s.dv, s1));
                const double e2 = std::max({rel(duu, s.duu, s1), rel(dvv, s.dvv, s1), rel(duv1, s.duv, s1),
                                            rel(duv2, s.duv, s1)});
                EXPECT_LE(e1, 1e-5) << "patch " << f << " uv " << u << "," << v;
                EXPECT_LE(e2, 1e-5) << "patch " << f << " uv " << u << "," << v;
                worst1 = std::max(worst1, e1);
                worst2 = std::max(worst2, e2);
            }
        }
        std::printf("[ derivatives ] %-10s (%d regular, %d irregular patches): first %.2e, second %.2e\n",
                    name.c_str(), regular, irregular, worst1, worst2);
    }
}

// Distance, in barycentric units, from (u, v) to the nearest extraordinary corner of PATCH.
double extraordinaryCornerDistance(const PatchInfo& patch, double u, double v) {
    const double bary[3] = {1 - u - v, u, v};
    double d = 1e300;
    for (int c = 0; c < 3; ++c)
        if (patch.cornerExtraordinary[c]) d = std::min(d, 1 - bary[c]);
    return d;
}

// Derivatives over the whole triangle, near extraordinary corners too, at several
// approximation depths, so that every kind of Bfr sub-patch is sampled: regular corner
// children, rotated middle children, and the Gregory end caps of the deepest level (within
// 2^-level of an extraordinary corner). A small step keeps the central differences inside
// one sub-patch almost always. Outside the end caps all derivatives are exact (box-spline
// sub-patches); inside them OpenSubdiv's Gregory derivatives are an approximation (they
// differentiate the Bezier patch of the current (u, v), not the rational Gregory patch):
// measured up to ~3 % for first and ~100 % for second derivatives, so there only the first
// derivatives get a loose bound and the sizes are reported.
TEST(LoopLimitSurface, DerivativesInEverySubPatch) {
    std::mt19937 rng(7);
    const double h = 1e-6;
    for (const auto& [name, mesh] :
         std::vector<NamedMesh>{{"cuboid", makeCuboid(2, 1, 1)},
                                {"bipyramid3", makeBipyramid(3, 20)},
                                {"bipyramid5", makeBipyramid(5, 21)}}) {
        for (int level : {1, 2, 4, 6, 8}) {
            SCOPED_TRACE(name + " approx level " + std::to_string(level));
            LimitSurface surface(mesh, surfaceOptions(level));
            std::vector<double> outside, capFirst, capSecond;
            for (int f = 0; f < surface.numPatches(); ++f) {
                ASSERT_FALSE(surface.patch(f).regular);
                for (const Vec2& uv : interiorSamples(rng, 200, 2e-3)) {
                    const double u = uv.x(), v = uv.y();
                    const SurfacePoint s = surface.evaluate(f, u, v);
                    const SurfacePoint su0 = surface.evaluate(f, u - h, v), su1 = surface.evaluate(f, u + h, v);
                    const SurfacePoint sv0 = surface.evaluate(f, u, v - h), sv1 = surface.evaluate(f, u, v + h);
                    const double scale1 = std::max(s.du.norm(), s.dv.norm());
                    const double scale2 = std::max({s.duu.norm(), s.duv.norm(), s.dvv.norm(), scale1});
                    const double e1 = std::max(((su1.p - su0.p) / (2 * h) - s.du).norm(),
                                               ((sv1.p - sv0.p) / (2 * h) - s.dv).norm()) /
                                      scale1;
                    const double e2 = std::max({((su1.du - su0.du) / (2 * h) - s.duu).norm(),
                                                ((sv1.du - sv0.du) / (2 * h) - s.duv).norm(),
                                                ((su1.dv - su0.dv) / (2 * h) - s.duv).norm(),
                                                ((sv1.dv - sv0.dv) / (2 * h) - s.dvv).norm()}) /
                                      scale2;
                    if (extraordinaryCornerDistance(surface.patch(f), u, v) < std::ldexp(1.0, -level) + 2 * h) {
                        capFirst.push_back(e1);
                        capSecond.push_back(e2);
                    } else {
                        outside.push_back(std::max(e1, e2));
                    }
                }
            }
            auto worst = [](const std::vector<double>& e) { return e.empty() ? 0.0 : *std::max_element(e.begin(), e.end()); };
            // A sample within h of a sub-patch boundary may straddle it; allow a handful.
            const auto outliers = std::count_if(outside.begin(), outside.end(), [](double e) { return e > 1e-5; });
            EXPECT_LE(outliers, 2) << "of " << outside.size() << " samples outside the end caps; worst " << worst(outside);
            // In the end caps the pseudo-derivatives still point the right way (a few per cent).
            EXPECT_LE(worst(capFirst), 0.1);
            std::sort(outside.begin(), outside.end());
            std::printf("[ all sub-patches ] %-10s approx %d: outside end caps (%zu) worst %.1e; in end caps (%zu) first "
                        "%.1e, second %.1e\n",
                        name.c_str(), level, outside.size(), outside.empty() ? 0.0 : outside[outside.size() - 1 - std::min<std::size_t>(outside.size() - 1, std::size_t(outliers))],
                        capFirst.size(), worst(capFirst), worst(capSecond));
        }
    }
}

// A point of a shared control edge evaluated from both adjacent patches: same position,
// same normal. Edge j of a patch runs from corner j to corner j+1; the neighbour traverses
// it in the opposite direction, so fraction t on one side is 1 - t on the other.
TEST(LoopLimitSurface, SharedEdgesAgreeFromBothPatches) {
    for (const auto& [name, mesh] :
         std::vector<NamedMesh>{{"torus", makeTorus(3, 1, 10, 6)},
                                {"cuboid", makeCuboid(2, 1, 1)},
                                {"bipyramid4", makeBipyramid(4, 9)},
                                {"bipyramid8", makeBipyramid(8, 10)},
                                {"hand480", loadControlMesh(asset("hand480.off")).mesh}}) {
        SCOPED_TRACE(name);
        LimitSurface surface(mesh, surfaceOptions());
        const double D = surface.diameter();
        std::map<std::pair<int, int>, std::pair<int, int>> halfedge;  // (a, b) -> (face, edge index)
        for (int f = 0; f < int(mesh.faces.size()); ++f)
            for (int j = 0; j < 3; ++j) halfedge[{mesh.faces[f][j], mesh.faces[f][(j + 1) % 3]}] = {f, j};
        double worstP = 0, worstN = 0;
        for (const auto& [ab, fj] : halfedge) {
            const auto it = halfedge.find({ab.second, ab.first});
            ASSERT_NE(it, halfedge.end());
            const auto [g, k] = it->second;
            for (double t : {0.0, 0.13, 0.25, 0.5, 0.71, 0.9, 1.0}) {
                const Vec2 a = edgeUV(fj.second, t), b = edgeUV(k, 1 - t);
                const SurfacePoint pa = surface.evaluate(fj.first, a.x(), a.y());
                const SurfacePoint pb = surface.evaluate(g, b.x(), b.y());
                const double ep = (pa.p - pb.p).norm();
                EXPECT_LE(ep, 1e-12 * D) << "faces " << fj.first << "/" << g << " t " << t;
                worstP = std::max(worstP, ep / D);
                if (t > 0 && t < 1) {  // normals at extraordinary corners are limits; skip corners
                    const double en = (pa.normal() - pb.normal()).norm();
                    EXPECT_LE(en, 1e-9) << "faces " << fj.first << "/" << g << " t " << t;
                    worstN = std::max(worstN, en);
                }
            }
        }
        std::printf("[ shared edges ] %-10s position %.2e D, normal %.2e\n", name.c_str(), worstP, worstN);
    }
}

}  // namespace
