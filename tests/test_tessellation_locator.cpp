// TessellationLocator: ray casts against a uniform tessellation agree with a brute-force
// ray/triangle intersection over every triangle, the recovered (patch, u, v) evaluates to
// the hit point within the tessellation's sag, rays that miss report no hit, and the
// nearest vertex equals a brute-force scan.
#include "medialoop/mesh/ShapeGenerators.h"
#include "medialoop/surface/LimitSurface.h"
#include "medialoop/surface/Tessellation.h"
#include "medialoop/surface/TessellationLocator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <random>

using namespace medialoop;

namespace {

// Möller-Trumbore in double: the nearest t >= 0 over all triangles, or none.
std::optional<double> bruteForceRay(const Tessellation& t, const Vec3& o, const Vec3& d) {
    double best = std::numeric_limits<double>::infinity();
    for (const Tri& tri : t.triangles) {
        const Vec3& a = t.vertices[std::size_t(tri[0])].geom.p;
        const Vec3& b = t.vertices[std::size_t(tri[1])].geom.p;
        const Vec3& c = t.vertices[std::size_t(tri[2])].geom.p;
        const Vec3 e1 = b - a, e2 = c - a, p = d.cross(e2);
        const double det = e1.dot(p);
        if (std::abs(det) < 1e-300) continue;
        const Vec3 s = o - a;
        const double u = s.dot(p) / det;
        if (u < 0 || u > 1) continue;
        const Vec3 q = s.cross(e1);
        const double v = d.dot(q) / det;
        if (v < 0 || u + v > 1) continue;
        const double tt = e2.dot(q) / det;
        if (tt >= 0 && tt < best) best = tt;
    }
    if (!std::isfinite(best)) return std::nullopt;
    return best;
}

// The tessellation's sag: the largest distance between a triangle's centroid and the
// surface at the centroid of its corners' (u, v) in its patch.
double sag(const LimitSurface& s, const Tessellation& t) {
    double m = 0;
    for (std::size_t ti = 0; ti < t.triangles.size(); ++ti) {
        const int k = t.trianglePatch[ti];
        Vec3 centroid = Vec3::Zero();
        Vec2 uv = Vec2::Zero();
        for (int g : t.triangles[ti]) {
            centroid += t.vertices[std::size_t(g)].geom.p / 3.0;
            const auto& ids = t.patchVertexIds[std::size_t(k)];
            for (std::size_t j = 0; j < ids.size(); ++j)
                if (ids[j] == g) uv += t.patchUV[std::size_t(k)][j] / 3.0;
        }
        m = std::max(m, (s.position(k, uv.x(), uv.y()) - centroid).norm());
    }
    return m;
}

struct Case {
    const char* name;
    TriMesh mesh;
    int level;
};

class LocatorTest : public ::testing::TestWithParam<int> {};

Case makeCase(int i) {
    if (i == 0) return {"icosphere", makeIcosphere(1), 6};
    return {"torus", makeTorus(3, 1, 12, 6), 4};
}

TEST_P(LocatorTest, RaysTowardTheCentreHitLikeBruteForce) {
    const Case c = makeCase(GetParam());
    SCOPED_TRACE(c.name);
    const LimitSurface surface(c.mesh);
    const Tessellation t = tessellate(surface, c.level);
    const TessellationLocator loc(t);
    ASSERT_EQ(loc.numTriangles(), int(t.triangles.size()));
    ASSERT_EQ(loc.numVertices(), int(t.vertices.size()));
    const double D = surface.diameter();
    const double tol = 2.0 * sag(surface, t) + 1e-12 * D;
    std::mt19937 rng(7);
    std::normal_distribution<double> n01;
    std::uniform_real_distribution<double> jitter(-0.05, 0.05);
    int hits = 0, misses = 0, patchesCrossed = 0;
    for (int i = 0; i < 300; ++i) {
        const Vec3 dir = Vec3(n01(rng), n01(rng), n01(rng)).normalized();
        // From outside, toward the centre (jittered off it so that torus rays also hit).
        const Vec3 origin = 2.0 * D * dir;
        const Vec3 target = D * Vec3(jitter(rng), jitter(rng), jitter(rng));
        const Vec3 d = target - origin;
        const auto hit = loc.raycast(origin, d);
        const auto ref = bruteForceRay(t, origin, d);
        ASSERT_EQ(hit.has_value(), ref.has_value()) << "ray " << i;
        if (!hit) {
            ++misses;
            continue;
        }
        ++hits;
        EXPECT_LT((hit->point - (origin + *ref * d)).norm(), 1e-12 * D) << "ray " << i;
        EXPECT_NEAR(hit->t, *ref, 1e-12 * D / d.norm());
        ASSERT_GE(hit->triangle, 0);
        ASSERT_LT(hit->triangle, int(t.triangles.size()));
        EXPECT_EQ(hit->patch, t.trianglePatch[std::size_t(hit->triangle)]);
        EXPECT_GE(hit->u, -1e-12);
        EXPECT_GE(hit->v, -1e-12);
        EXPECT_LE(hit->u + hit->v, 1 + 1e-12);
        EXPECT_LT((surface.position(hit->patch, hit->u, hit->v) - hit->point).norm(), tol) << "ray " << i;
        for (int g : t.triangles[std::size_t(hit->triangle)])
            if (t.vertices[std::size_t(g)].patch != hit->patch) {
                ++patchesCrossed;
                break;
            }
    }
    if (GetParam() == 0) {
        EXPECT_EQ(hits, 300);  // every ray toward the sphere's centre hits it
    } else {
        EXPECT_GT(hits, 60);   // the torus: rays near its axis pass through the hole
        EXPECT_GT(misses, 20);
    }
    // Triangles at shared edges and corners, whose vertices another patch evaluated, are hit.
    EXPECT_GT(patchesCrossed, 0);
    if (GetParam() == 1) {
        // Through the torus's hole along its axis, and past it: no hit.
        EXPECT_FALSE(loc.raycast(Vec3(0, 0, 2 * D), Vec3(0, 0, -1)));
        EXPECT_FALSE(loc.raycast(Vec3(0, 0, -2 * D), Vec3(0.01, 0.02, 1)));
    }
    EXPECT_FALSE(loc.raycast(Vec3(2 * D, 0, 0), Vec3(1, 0, 0)));             // away from it
    EXPECT_FALSE(loc.raycast(Vec3(2 * D, 2 * D, 0), Vec3(0, 0, 1)));         // beside it
    EXPECT_FALSE(loc.raycast(Vec3(2 * D, 0, 0), Vec3(0, 0, 0)));             // no direction
}

TEST_P(LocatorTest, NearestVertexEqualsBruteForce) {
    const Case c = makeCase(GetParam());
    SCOPED_TRACE(c.name);
    const LimitSurface surface(c.mesh);
    const Tessellation t = tessellate(surface, c.level);
    const TessellationLocator loc(t);
    const double D = surface.diameter();
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> box(-D, D);
    for (int i = 0; i < 1000; ++i) {
        const Vec3 p(box(rng), box(rng), box(rng));
        int best = -1;
        double bd = std::numeric_limits<double>::infinity();
        for (std::size_t j = 0; j < t.vertices.size(); ++j) {
            const double d = (t.vertices[j].geom.p - p).squaredNorm();
            if (d < bd) bd = d, best = int(j);
        }
        const int got = loc.nearestVertex(p);
        ASSERT_GE(got, 0);
        EXPECT_EQ((t.vertices[std::size_t(got)].geom.p - p).squaredNorm(), bd) << "point " << i;
        EXPECT_EQ(got, best) << "point " << i;
    }
    // A tessellation vertex is its own nearest vertex.
    for (std::size_t j = 0; j < t.vertices.size(); j += 17) EXPECT_EQ(loc.nearestVertex(t.vertices[j].geom.p), int(j));
}

INSTANTIATE_TEST_SUITE_P(Shapes, LocatorTest, ::testing::Values(0, 1),
                         [](const ::testing::TestParamInfo<int>& i) { return i.param == 0 ? "Icosphere" : "Torus"; });

TEST(Locator, EmptyTessellation) {
    const Tessellation t;
    const TessellationLocator loc(t);
    EXPECT_EQ(loc.nearestVertex(Vec3(0, 0, 0)), -1);
    EXPECT_FALSE(loc.raycast(Vec3(0, 0, 1), Vec3(0, 0, -1)));
}

TEST(VertexValences, CountIncidentFaces) {
    const TriMesh cube = makeCuboid(2, 1, 1);
    const std::vector<int> v = vertexValences(cube);
    ASSERT_EQ(v.size(), cube.points.size());
    int six = 0, four = 0, sum = 0;
    for (int x : v) {
        six += x == 6;
        four += x == 4;
        sum += x;
    }
    EXPECT_EQ(six, 2);   // (-,-,-) and (+,+,+)
    EXPECT_EQ(four, 6);
    EXPECT_EQ(sum, 3 * int(cube.faces.size()));
    // LimitSurface's corner valences are the same numbers.
    const LimitSurface s(cube);
    for (int k = 0; k < s.numPatches(); ++k)
        for (int j = 0; j < 3; ++j) EXPECT_EQ(s.patch(k).cornerValence[std::size_t(j)], v[std::size_t(cube.faces[std::size_t(k)][std::size_t(j)])]);
}

}  // namespace
