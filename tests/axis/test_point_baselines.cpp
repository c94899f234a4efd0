// The point-based baselines (medial/PointBaselines.h) against their definitions and known
// answers: on samples of a sphere every inner pole and every inner shrinking ball is the
// sphere's centre and radius, the outer ones unbounded; on a real surface their balls are empty
// of samples (the defining property, brute force) and their medial points lie near the smooth
// method's, without being them.
#include "AxisTestUtil.h"

#include "medialoop/base/Errors.h"
#include "medialoop/medial/PointBaselines.h"
#include "medialoop/pipeline/Pipeline.h"
#include "medialoop/mesh/MeshIO.h"
#include "medialoop/mesh/ShapeGenerators.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

using namespace medialoop;
using namespace axistest;
using mltest::TempDir;

namespace {

// Smallest distance from C to any sample other than EXCEPT.
double nearestSample(const Tessellation& t, const Vec3& c, std::size_t except) {
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < t.vertices.size(); ++j)
        if (j != except) d = std::min(d, (t.vertices[j].geom.p - c).norm());
    return d;
}

}  // namespace

TEST(PointBaselines, OnSphereSamplesTheInnerBallsAreTheSphereAndTheOuterOnesUnbounded) {
    const Vec3 c(0.1, -0.2, 0.3);
    const double R = 2.0;
    const Tessellation t = sphereSamples(c, R);
    ASSERT_EQ(t.vertices.front().geom.normal().dot(t.vertices.front().geom.p - c) > 0, true);
    const MedialSpheres poles = voronoiPoles(t, 2 * R), balls = shrinkingBallOnPoints(t, 2 * R, 1e-9 * R);
    // Near-cospherical samples make thin Delaunay tetrahedra, whose circumcentres amplify the
    // jitter by ~1/angle^2 (1e-11 R -> ~1e-9 R); so does the tangent ball through a near sample.
    struct Case {
        const char* name;
        const MedialSpheres* s;
        double tolerance;
    };
    for (const Case& k : {Case{"poles", &poles, 1e-6 * R}, Case{"shrinking", &balls, 1e-6 * R}}) {
        SCOPED_TRACE(k.name);
        double worst = 0;
        for (std::size_t i = 0; i < t.vertices.size(); ++i) {
            ASSERT_NE(k.s->inner[i].status, SphereStatus::Unbounded) << i;
            worst = std::max(worst, (k.s->inner[i].centre - c).norm());
            EXPECT_LT((k.s->inner[i].centre - c).norm(), k.tolerance) << i;
            EXPECT_NEAR(k.s->inner[i].radius, R, k.tolerance) << i;
            EXPECT_EQ(k.s->outer[i].status, SphereStatus::Unbounded) << i;
        }
        std::printf("%s: inner centres within %.3g R of the sphere's centre\n", k.name, worst / R);
    }
}

TEST(PointBaselines, BallsAreEmptyOfSamplesAndNearTheSmoothMethodsOnARealMesh) {
    const AxisRun run = runAxis(loadControlMesh(asset("hand480.off")).mesh, 4);
    const double D = run.surface->diameter(), tau = 1e-9 * D;
    const MedialSpheres poles = voronoiPoles(run.foot, D), balls = shrinkingBallOnPoints(run.foot, D, tau);
    struct Named {
        const char* name;
        const MedialSpheres* s;
    };
    for (const Named& m : {Named{"poles", &poles}, Named{"shrinking", &balls}}) {
        SCOPED_TRACE(m.name);
        std::vector<double> offset;
        int checked = 0;
        for (std::size_t i = 0; i < run.foot.vertices.size(); i += 7) {
            for (const auto* side : {&m.s->inner, &m.s->outer}) {
                const MedialSphere& b = (*side)[i];
                if (b.status == SphereStatus::Unbounded) continue;
                // The defining property: no sample strictly inside the ball.
                EXPECT_GE(nearestSample(run.foot, b.centre, i), b.radius * (1 - 1e-9) - tau) << "foot point " << i;
                ++checked;
            }
            const MedialSphere& smooth = run.spheres.inner[i];
            if (smooth.status == SphereStatus::Converged && m.s->inner[i].status != SphereStatus::Unbounded)
                offset.push_back((m.s->inner[i].centre - smooth.centre).norm() / D);
        }
        EXPECT_GT(checked, 500);
        ASSERT_GT(offset.size(), 200u);
        std::sort(offset.begin(), offset.end());
        const double median = offset[offset.size() / 2];
        std::printf("%s: inner medial points vs the smooth method's: median %.3g D, 90%% %.3g D\n", m.name, median,
                    offset[offset.size() * 9 / 10]);
        EXPECT_LT(median, 0.02);   // the same medial axis, approximately
        EXPECT_GT(median, 1e-7);   // but not the smooth method's spheres
    }
}

TEST(PointBaselines, SameResultTwice) {
    const AxisRun run = runAxis(makeTorus(3.0, 1.0, 16, 8), 3);
    const double D = run.surface->diameter();
    const MedialSpheres a = voronoiPoles(run.foot, D), b = voronoiPoles(run.foot, D);
    const MedialSpheres c = shrinkingBallOnPoints(run.foot, D, 1e-9 * D), d = shrinkingBallOnPoints(run.foot, D, 1e-9 * D);
    for (std::size_t i = 0; i < run.foot.vertices.size(); ++i) {
        EXPECT_EQ(a.inner[i].centre, b.inner[i].centre);
        EXPECT_EQ(c.inner[i].centre, d.inner[i].centre);
        EXPECT_EQ(c.outer[i].radius, d.outer[i].radius);
    }
}

// `--method`: the pipeline runs a baseline in place of the smooth search, and everything after
// it (soups, lfs) is built on the baseline's spheres.
TEST(PointBaselines, PipelineMethodRunsTheBaselineOnTheSameFootPoints) {
    TempDir tmp;
    PipelineParams p;
    p.meshPath = asset("hand480.off");
    p.level = 2;
    p.computeSampling = false;
    p.cacheDir = tmp.str("cache");
    p.method = MedialMethod::VoronoiPoles;
    const auto r = runPipeline(p, nullptr, {}, nullptr);
    ASSERT_TRUE(r->error.empty()) << r->error;
    const MedialSpheres direct = voronoiPoles(*r->foot, r->surface->diameter());
    ASSERT_EQ(r->spheres->inner.size(), direct.inner.size());
    for (std::size_t i = 0; i < direct.inner.size(); ++i) EXPECT_EQ(r->spheres->inner[i].centre, direct.inner[i].centre);
    ASSERT_TRUE(r->lfs);
    EXPECT_GT(r->axis->inner.triangles.size(), 0u);
    EXPECT_EQ(parseMedialMethod("shrinking-points"), MedialMethod::ShrinkingPoints);
    EXPECT_THROW(parseMedialMethod("power-crust"), InputError);
    EXPECT_FALSE(std::filesystem::exists(tmp.str("cache"))) << "baselines are not cached";
}

// Foot points on a flat face are coplanar up to round-off: the Delaunay slivers between them
// have circumcentres far along the normal (1e15 on this prism at l = 2, before they were
// dropped). Such a "pole" put an inner sphere outside the shape, its soup through the surface,
// lfs = 0 along a curve, and the eps-sampling on it ran for hours.
TEST(PointBaselines, FlatFacesGiveNoSliverPoles) {
    const TriMesh cross = makeCrossPrism(0.5, 0.8);
    for (int level : {2, 3, 4}) {
        SCOPED_TRACE("level " + std::to_string(level));
        const AxisRun run = runAxis(cross, level);
        const double D = run.surface->diameter();
        const MedialSpheres poles = voronoiPoles(run.foot, D);
        int bounded = 0;
        for (std::size_t i = 0; i < run.foot.vertices.size(); ++i) {
            const MedialSphere& b = poles.inner[i];
            if (b.status == SphereStatus::Unbounded) continue;
            ++bounded;
            EXPECT_LE(b.radius, D) << "foot point " << i;  // an inner ball fits in the shape
            EXPECT_GE(nearestSample(run.foot, b.centre, i), b.radius * (1 - 1e-9)) << "foot point " << i;
        }
        EXPECT_GT(bounded, int(run.foot.vertices.size()) * 9 / 10);
    }
    TempDir tmp;
    const std::string path = tmp.str("cross.obj");
    writeObj(path, cross);
    PipelineParams p;
    p.meshPath = path;
    p.level = 2;
    p.method = MedialMethod::VoronoiPoles;
    p.useCache = false;
    const auto r = runPipeline(p, nullptr, {}, nullptr);
    ASSERT_TRUE(r->error.empty()) << r->error;
    ASSERT_TRUE(r->eps);
    EXPECT_LT(r->eps->subTriangles, 20000) << "the sampling of lfs near 0 along a curve runs to its depth cap";
    EXPECT_EQ(r->eps->depthCapped, 0);
}
