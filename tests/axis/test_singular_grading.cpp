// Foot points graded toward singular extraordinary vertices (surface/SingularGrading.h): the
// graded tessellation is still a closed oriented mesh, its ring samples sit at the stated
// parameter distances (checked through Loop's eigenstructure: along a ray into an EV of valence
// n the limit surface approaches the EV like lambda1(n)^k at parameter distance 2^-k), and the
// soups built on it follow the shrinking spheres toward the EV instead of one long flap.
#include "AxisTestUtil.h"
#include "TestUtil.h"

#include "medialoop/base/Errors.h"
#include "medialoop/mesh/ExtraordinaryVertices.h"
#include "medialoop/surface/SingularGrading.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace medialoop;
using namespace axistest;
using namespace mltest;

namespace {

// A ring sample's EV (the singular corner of its patch) and ring index j: its barycentric
// distance from that corner is 2^-j / l.
struct RingOf {
    int ev = -1;
    int ring = -1;
};

RingOf ringOf(const LimitSurface& s, const SurfaceSample& x, int level) {
    const PatchInfo& info = s.patch(x.patch);
    const double w[3] = {1 - x.u - x.v, x.u, x.v};
    RingOf r;
    for (int i = 0; i < 3; ++i) {
        if (!info.cornerExtraordinary[i] || loopEigenstructure(info.cornerValence[i]).boundedCurvature) continue;
        const double d = (1 - w[i]) * level;  // in units of the foot spacing
        if (d <= 0 || d > 0.5 + 1e-12) continue;
        const double j = -std::log2(d);
        if (std::abs(j - std::round(j)) < 1e-9) r = {info.cornerVertex[i], int(std::lround(j))};
    }
    return r;
}

// EXPECTED_RATIO: how the distance to the EV shrinks from ring to ring; <= 0: lambda1(n).
void checkGraded(const NamedMesh& nm, int level, int rings, LimitSurface::Evaluator evaluator,
                 double expectedRatio = 0) {
    SCOPED_TRACE(nm.name + " " + LimitSurface::toString(evaluator));
    LimitSurface::Options so;
    so.evaluator = evaluator;
    LimitSurface surface(nm.mesh, so);
    const Tessellation uniform = tessellate(surface, level);
    const Tessellation graded = gradeTowardSingularVertices(surface, uniform, rings);
    const std::vector<int> val = valences(nm.mesh);
    std::size_t ringSamples = 0;
    const std::vector<int> singular = singularVertices(surface);
    ASSERT_FALSE(singular.empty());
    for (int v : singular) ringSamples += std::size_t(val[std::size_t(v)]) * std::size_t(rings);

    // Counts: every foot edge at a singular EV gains RINGS samples, every corner triangle
    // becomes 2 RINGS + 1 triangles; nothing else changes.
    EXPECT_EQ(graded.vertices.size(), uniform.vertices.size() + ringSamples);
    EXPECT_EQ(graded.triangles.size(), uniform.triangles.size() + 2 * ringSamples);
    EXPECT_EQ(graded.trianglePatch.size(), graded.triangles.size());
    EXPECT_EQ(graded.singularRings, rings);
    EXPECT_EQ(badEdgeCount(graded.triangles), 0) << "graded foot mesh is not closed and consistently oriented";
    for (std::size_t i = 0; i < uniform.vertices.size(); ++i)
        ASSERT_EQ(graded.vertices[i].geom.p, uniform.vertices[i].geom.p) << "uniform foot point " << i << " moved";

    // Every ring sample: evaluated where it says, at ring j of a singular EV; the distances
    // from the EV's limit point of consecutive rings shrink by lambda1(n).
    const std::vector<Vec3> limit = limitPoints(nm.mesh);
    std::map<std::pair<int, int>, std::vector<double>> distByEvRing;  // (ev, ring) -> distances
    for (std::size_t i = uniform.vertices.size(); i < graded.vertices.size(); ++i) {
        const SurfaceSample& x = graded.vertices[i];
        EXPECT_LT((x.geom.p - surface.position(x.patch, x.u, x.v)).norm(), 1e-12 * surface.diameter());
        const RingOf r = ringOf(surface, x, level);
        ASSERT_GE(r.ev, 0) << "sample " << i << " at (" << x.u << ", " << x.v << ") is not on a ring";
        ASSERT_GE(r.ring, 1);
        ASSERT_LE(r.ring, rings);
        distByEvRing[{r.ev, r.ring}].push_back((x.geom.p - limit[std::size_t(r.ev)]).norm());
    }
    for (int v : singular) {
        const double lambda1 = expectedRatio > 0 ? expectedRatio : loopEigenstructure(val[std::size_t(v)]).lambda1;
        for (int j = 1; j <= rings; ++j)
            ASSERT_EQ((distByEvRing[{v, j}].size()), std::size_t(val[std::size_t(v)])) << "EV " << v << " ring " << j;
        // Mean over the ring's samples; the subdominant eigenvalue dominates from ring ~4 on.
        auto mean = [&](int j) {
            double s = 0;
            for (double d : distByEvRing[{v, j}]) s += d;
            return s / double(distByEvRing[{v, j}].size());
        };
        const double ratio = mean(rings) / mean(rings - 1);
        EXPECT_NEAR(ratio, lambda1, 0.08 * lambda1) << "EV " << v << " valence " << val[std::size_t(v)];
    }
}

}  // namespace

TEST(SingularGrading, RingsAreClosedAndWhereLoopsEigenstructureSaysForValence3And8) {
    checkGraded({"bipyramid3", makeBipyramid(3)}, 3, 8, LimitSurface::Evaluator::Exact);
    checkGraded({"bipyramid8", makeBipyramid(8)}, 2, 8, LimitSurface::Evaluator::Exact);
}

TEST(SingularGrading, RingsAreClosedOnARealMesh) {
    checkGraded({"hand480", loadControlMesh(asset("hand480.off")).mesh}, 2, 8, LimitSurface::Evaluator::Exact);
}

// Bfr's Gregory end cap (within 2^-approxLevel of the EV) is a polynomial patch with a regular
// parameterisation at the corner: there the distance halves from ring to ring instead of
// shrinking by lambda1 -- the cap, not the Loop surface, sets the geometry the spheres see.
TEST(SingularGrading, InsideBfrsGregoryCapTheRingsHalveTheDistance) {
    checkGraded({"bipyramid3", makeBipyramid(3)}, 3, 9, LimitSurface::Evaluator::Bfr, 0.5);
    checkGraded({"bipyramid8", makeBipyramid(8)}, 2, 9, LimitSurface::Evaluator::Bfr, 0.5);
}

TEST(SingularGrading, NoSingularVertexOrNoRingsLeavesTheFootUnchanged) {
    // The octahedron's vertices all have valence 4 (bounded curvature).
    const TriMesh oct = makeBipyramid(4);
    LimitSurface surface(oct);
    const Tessellation uniform = tessellate(surface, 3);
    EXPECT_TRUE(singularVertices(surface).empty());
    const Tessellation graded = gradeTowardSingularVertices(surface, uniform, 6);
    EXPECT_EQ(graded.vertices.size(), uniform.vertices.size());
    EXPECT_EQ(graded.triangles, uniform.triangles);
    EXPECT_EQ(graded.singularRings, 0);
    LimitSurface s8(makeBipyramid(8));
    const Tessellation u8 = tessellate(s8, 3);
    EXPECT_EQ(gradeTowardSingularVertices(s8, u8, 0).triangles, u8.triangles);
    EXPECT_THROW(gradeTowardSingularVertices(s8, u8, -1), InputError);
}

// The point of grading: with the exact evaluator the inner sphere radius at foot points on
// the rings of a singular EV shrinks toward the EV, and the soup shows it: the medial
// triangle at the EV corner is no longer one flap from the sheet to the EV's sphere.
TEST(SingularGrading, SoupFollowsTheShrinkingSpheresIntoAValence3Ev) {
    const TriMesh mesh = makeBipyramid(3);
    LimitSurface::Options so;
    so.evaluator = LimitSurface::Evaluator::Exact;
    LimitSurface surface(mesh, so);
    PatchBvh bvh(surface, 16);
    MedialSphereOptions o;
    o.tolExp = 9;
    const int level = 3, rings = 8;
    const Tessellation uniform = tessellate(surface, level);
    const Tessellation graded = gradeTowardSingularVertices(surface, uniform, rings);
    const MedialSpheres su = computeMedialSpheres(surface, bvh, uniform, o);
    const MedialSpheres sg = computeMedialSpheres(surface, bvh, graded, o);
    const MedialAxis au = buildMedialAxis(uniform, su), ag = buildMedialAxis(graded, sg);
    const double D = surface.diameter();

    // Longest soup edge at each singular EV's medial point, uniform vs graded.
    auto longestEdgeAt = [](const MedialSoup& soup, int v) {
        double m = 0;
        for (const Tri& t : soup.triangles)
            for (int i = 0; i < 3; ++i)
                if (t[i] == v)
                    for (int k = 1; k < 3; ++k)
                        m = std::max(m, (soup.points[std::size_t(t[(i + k) % 3])] - soup.points[std::size_t(v)]).norm());
        return m;
    };
    for (int v : singularVertices(surface)) {
        SCOPED_TRACE("EV " + std::to_string(v));
        // Ring radii, averaged per ring, decrease toward the EV.
        std::vector<double> sum(std::size_t(rings + 1), 0.0);
        std::vector<int> count(std::size_t(rings + 1), 0);
        for (std::size_t i = uniform.vertices.size(); i < graded.vertices.size(); ++i) {
            const RingOf r = ringOf(surface, graded.vertices[i], level);
            if (r.ev != v) continue;
            sum[std::size_t(r.ring)] += sg.inner[i].radius;
            ++count[std::size_t(r.ring)];
        }
        for (int j = 2; j <= rings; ++j)
            EXPECT_LT(sum[std::size_t(j)] / count[std::size_t(j)], sum[std::size_t(j - 1)] / count[std::size_t(j - 1)])
                << "ring " << j << " radius did not shrink";
        const double flapUniform = longestEdgeAt(au.inner, v), flapGraded = longestEdgeAt(ag.inner, v);
        std::printf("EV %d: longest inner soup edge at the EV: uniform %.3g D, graded %.3g D\n", v, flapUniform / D,
                    flapGraded / D);
        EXPECT_LT(flapGraded, 0.25 * flapUniform);
    }
}
