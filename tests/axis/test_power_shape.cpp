// Power crust's medial complex (medial/PowerShape.h) against analytic medial axes: the sphere's
// is its centre, the torus's the circle of radius R in its mid-plane. The complex is built from
// the Voronoi poles of samples taken on the analytic surfaces with exact normals, so these
// tests measure the construction and not the limit surface.
#include "AxisTestUtil.h"

#include "medialoop/medial/PointBaselines.h"
#include "medialoop/medial/PowerShape.h"
#include "medialoop/pipeline/Pipeline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

using namespace medialoop;
using namespace axistest;
using mltest::TempDir;

namespace {

SurfaceSample analyticSample(const Vec3& p, const Vec3& du, const Vec3& dv) {
    SurfaceSample s;
    s.geom.p = p;
    s.geom.du = du;
    s.geom.dv = dv;
    s.geom.duu = s.geom.duv = s.geom.dvv = Vec3::Zero();
    return s;
}

// NU x NV samples of the torus (R, r) about the z axis with outward normals, every sample
// moved by a fixed pseudo-random quarter step in u and v: on a regular grid every ring's samples
// lie on one circle, the Delaunay triangulation is degenerate and its flat cells give "poles"
// up to 11 r away from the tube (measured), which then cover the whole power diagram.
Tessellation torusSamples(double R, double r, int nu, int nv) {
    Tessellation t;
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            const double u = 2 * M_PI * (i + 0.5 * (j % 2) + 0.25 * std::sin(12.9898 * i + 78.233 * j)) / nu,
                         v = 2 * M_PI * (j + 0.25 * std::sin(39.346 * i + 11.135 * j)) / nv;
            const Vec3 p((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
            t.vertices.push_back(analyticSample(p, Vec3(-std::sin(u), std::cos(u), 0),
                                                Vec3(-std::sin(v) * std::cos(u), -std::sin(v) * std::sin(u), std::cos(v))));
        }
    return t;
}

// Every vertex of the soup is a pole of that side, by value (the complex adds no points).
void expectVerticesArePoles(const MedialSoup& soup, const std::vector<MedialSphere>& poles) {
    std::set<std::array<double, 3>> centres;
    for (const MedialSphere& m : poles)
        if (m.status != SphereStatus::Unbounded) centres.insert({m.centre.x(), m.centre.y(), m.centre.z()});
    for (const Tri& t : soup.triangles)
        for (int v : t) {
            ASSERT_GE(v, 0);
            ASSERT_LT(std::size_t(v), soup.points.size());
            const Vec3& p = soup.points[std::size_t(v)];
            EXPECT_TRUE(centres.count({p.x(), p.y(), p.z()})) << "soup vertex " << v << " is no pole of its side";
        }
}

}  // namespace

TEST(PowerShape, OnSphereSamplesTheInnerComplexIsAtTheCentreAndThereIsNoOuterOne) {
    const Vec3 c(0.1, -0.2, 0.3);
    const double R = 2.0;
    const Tessellation t = sphereSamples(c, R);
    const MedialSpheres poles = voronoiPoles(t, 2 * R);
    PowerShapeStatistics st;
    const MedialAxis shape = powerShape(poles, &st);
    ASSERT_GT(shape.inner.points.size(), 0u);
    // The poles' own bound on these samples (test_point_baselines: within 1e-6 R of the centre).
    for (const Vec3& p : shape.inner.points) EXPECT_LT((p - c).norm(), 1e-6 * R);
    for (double r : shape.inner.radii) EXPECT_NEAR(r, R, 1e-6 * R);
    expectVerticesArePoles(shape.inner, poles.inner);
    // Every outer pole of a convex sample is unbounded: nothing to triangulate outside.
    EXPECT_EQ(shape.outer.points.size(), 0u);
    EXPECT_EQ(shape.outer.triangles.size(), 0u);
    EXPECT_EQ(st.ambiguousPoles, 0);
    std::printf("sphere: %d distinct poles, %d hidden, %zu inner triangles\n", st.poles, st.hiddenPoles,
                shape.inner.triangles.size());
}

TEST(PowerShape, OnTorusSamplesTheInnerComplexLiesNearTheCircleOfRadiusR) {
    const double R = 3, r = 1;
    const Tessellation t = torusSamples(R, r, 96, 32);
    const MedialSpheres poles = voronoiPoles(t, 2 * (R + r));
    PowerShapeStatistics st;
    const MedialAxis shape = powerShape(poles, &st);
    ASSERT_GT(shape.inner.triangles.size(), 100u);
    expectVerticesArePoles(shape.inner, poles.inner);
    expectVerticesArePoles(shape.outer, poles.outer);
    auto toCircle = [&](const Vec3& p) { return std::hypot(std::hypot(p.x(), p.y()) - R, p.z()); };
    // Spacing h = 2 pi R / 96 ~ 0.2 along the ring, 2 pi r / 32 ~ 0.2 around the tube.
    double worst = 0, sum = 0;
    std::vector<int> covered(96, 0);
    for (const Tri& tri : shape.inner.triangles)
        for (int v : tri) {
            const Vec3& p = shape.inner.points[std::size_t(v)];
            worst = std::max(worst, toCircle(p));
            sum += toCircle(p);
            covered[std::size_t(int(std::floor((std::atan2(p.y(), p.x()) + M_PI) / (2 * M_PI) * 96)) % 96)] = 1;
        }
    const double mean = sum / double(3 * shape.inner.triangles.size());
    std::printf("torus: %d poles (%d hidden), %zu inner / %zu outer triangles, %d mixed facets; inner vertices to the "
                "circle: mean %.3g, max %.3g (r = 1)\n",
                st.poles, st.hiddenPoles, shape.inner.triangles.size(), shape.outer.triangles.size(), st.mixedFacets,
                mean, worst);
    // Near the core, not only inside the tube (0.0020 r and 0.00025 r when this was written).
    EXPECT_LT(worst, 0.01 * r);
    EXPECT_LT(mean, 0.002 * r);
    // The complex follows the whole circle, not a part of it.
    EXPECT_EQ(std::count(covered.begin(), covered.end(), 1), 96);
    // Outer vertices stay outside the tube.
    for (const Vec3& p : shape.outer.points) EXPECT_GT(toCircle(p), r);
}

TEST(PowerShape, SameResultTwiceAndThroughThePipeline) {
    TempDir tmp;
    PipelineParams p;
    p.meshPath = asset("hand480.off");
    p.level = 2;
    p.computeSampling = false;
    p.cacheDir = tmp.str("cache");
    p.method = MedialMethod::PowerShape;
    const auto r = runPipeline(p, nullptr, {}, nullptr);
    ASSERT_TRUE(r->error.empty()) << r->error;
    const MedialSpheres direct = voronoiPoles(*r->foot, r->surface->diameter());
    for (std::size_t i = 0; i < direct.inner.size(); ++i) EXPECT_EQ(r->spheres->inner[i].centre, direct.inner[i].centre);
    const MedialAxis again = powerShape(direct);
    ASSERT_GT(r->axis->inner.triangles.size(), 0u);
    EXPECT_EQ(r->axis->inner.points, again.inner.points);
    EXPECT_EQ(r->axis->inner.triangles, again.inner.triangles);
    EXPECT_EQ(r->axis->outer.triangles, again.outer.triangles);
    EXPECT_TRUE(r->lfs);
    EXPECT_EQ(parseMedialMethod("power-shape"), MedialMethod::PowerShape);
    EXPECT_STREQ(toString(MedialMethod::PowerShape), "power-shape");
}
