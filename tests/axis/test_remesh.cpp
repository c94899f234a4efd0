// lfs-aware Delaunay remeshing (seed ch. 6.2) checked by its consequences: a closed,
// manifold, outward, self-intersection-free mesh with vertices on the limit surface and
// bounded triangle shapes, certified an eps-sample and passing the independent check, with
// 8x fewer triangles than the seed's eps-sampling at the same eps; the certificate's rounds
// repairing a size too large to hold; and a triangle budget met within 10%.
#include "AxisTestUtil.h"
#include "medialoop/base/Errors.h"
#include "medialoop/mesh/ShapeGenerators.h"
#include "medialoop/sampling/EpsAnalysis.h"
#include "medialoop/sampling/LfsRemesh.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <map>

using namespace axistest;

namespace {

constexpr int kFootLevel = 3;

const AxisRun& axisOf(const std::string& name) { return sharedAxis(name, kFootLevel); }

}  // namespace

class RemeshShapes : public ::testing::TestWithParam<std::string> {};

TEST_P(RemeshShapes, ClosedWellShapedAndAnEpsSample) {
    const std::string shape = GetParam();
    const AxisRun& run = axisOf(shape);
    const double D = run.surface->diameter();
    for (double eps : {1.0, 0.5}) {
        RemeshOptions o;
        o.eps = eps;
        o.singularRadius = shape == "torus" ? 0 : 0.02 * D;
        const Remesh m = remeshLimitSurface(*run.bvh, *run.lfs, o);
        EXPECT_TRUE(m.quality.closed);
        EXPECT_TRUE(m.quality.manifold);
        EXPECT_TRUE(m.quality.outward);
        EXPECT_FALSE(m.quality.selfIntersecting);
        EXPECT_GE(m.quality.fractionAtLeast25, 0.99);
        // The vertices are limit-surface points: re-evaluating their (patch, u, v) gives them back.
        double off = 0;
        for (const EpsSample& v : m.vertices.samples) off = std::max(off, (run.surface->position(v.patch, v.u, v.v) - v.p).norm());
        EXPECT_LT(off, 1e-12 * D);
        EXPECT_LT(m.quality.maxProjection, 1e-3 * D);  // the domain was already close

        const EpsAnalysis an = analyzeEpsSampling(*run.surface, m.vertices, *run.lfs, 40);
        EpsSamplingOptions so;
        so.eps = eps;
        so.singularRadius = o.singularRadius;
        so.criterion = EpsCriterion::Seed;  // the comparison of the issue: the seed's sampling
        const EpsSampling seed = computeEpsSampling(*run.surface, *run.lfs, so);
        std::printf("%s eps %.2f: remesh %zu triangles in %zu rounds (seed's sample: %zu), min angle %.1f, %.1f%% >= 25 "
                    "deg; max ratio %.3f, %ld violations\n",
                    shape.c_str(), eps, m.vertices.triangles.size(), m.rounds.size(), seed.triangles.size(),
                    m.quality.minAngleDeg, 100 * m.quality.fractionAtLeast25, an.maxRatio, an.violations);
        EXPECT_EQ(an.violations, 0) << eps;
        // Proven, not only measured: the certificate holds (within the rounds).
        EXPECT_TRUE(m.certificate.certified()) << eps;
        EXPECT_EQ(m.certificate.violations + m.certificate.undecided, 0) << eps;
        // The target, at least 8x fewer triangles than the seed's sampling, on the
        // bundled meshes; the torus's seed sampling is already its level-2 tessellation (4
        // triangles per control face), which no graded mesh undercuts 8 times.
        if (shape == "torus") EXPECT_LT(m.vertices.triangles.size(), seed.triangles.size()) << eps;
        else EXPECT_LE(8 * m.vertices.triangles.size(), seed.triangles.size()) << eps;
    }
}

INSTANTIATE_TEST_SUITE_P(Shapes, RemeshShapes, ::testing::Values("eight400", "bunny440", "torus"));

// On the default mesh, as the issue asks: 3500 is the seed's Fig. 1.1 budget, which the
// eps-sampling cannot reach on hand480 (eps = 1 needs about 3,500 with the tight criterion at
// l = 3, about 30,000 with the seed's).
TEST(RemeshBudget, LandsWithinTenPercent) {
    const AxisRun& run = axisOf("hand480");
    for (long n : {3500L, 20000L}) {
        RemeshOptions o;
        o.eps = 1;
        const RemeshBudgetFit fit = fitRemeshBudget(*run.bvh, *run.lfs, n, o);
        const long got = long(fit.remesh.vertices.triangles.size());
        std::printf("budget %ld: %ld triangles after %zu probes (scale %.3f)\n", n, got, fit.probes.size(),
                    fit.remesh.sizeScale);
        EXPECT_NEAR(double(got), double(n), 0.1 * double(n));
        EXPECT_TRUE(fit.remesh.quality.closed && fit.remesh.quality.manifold);
    }
}

// A size scale far too large for eps (3 lfs at eps = 1): the first mesh is no eps-sample, and
// the rounds refine where the certificate failed until it holds, far below the triangles of a
// uniformly smaller size.
TEST(RemeshRounds, RefineWhereTheCertificateFails) {
    const AxisRun& run = axisOf("eight400");
    RemeshOptions o;
    o.eps = 1;
    o.singularRadius = 0.02 * run.surface->diameter();
    o.sizeScale = 2;
    o.maxRounds = 8;
    const Remesh m = remeshLimitSurface(*run.bvh, *run.lfs, o);
    ASSERT_GE(m.rounds.size(), 2u);
    EXPECT_GT(m.rounds.front().violations, 0);
    for (std::size_t i = 1; i < m.rounds.size(); ++i) EXPECT_GT(m.rounds[i].triangles, m.rounds[i - 1].triangles);
    EXPECT_TRUE(m.certificate.certified());
    const EpsAnalysis an = analyzeEpsSampling(*run.surface, m.vertices, *run.lfs, 40);
    EXPECT_EQ(an.violations, 0);
    std::printf("size 2 lfs: %zu rounds, %ld -> %ld triangles, max ratio %.3f\n", m.rounds.size(),
                m.rounds.front().triangles, m.rounds.back().triangles, an.maxRatio);
    o.sizeScale = 0.5;
    o.certify = false;
    EXPECT_LT(m.vertices.triangles.size(), remeshLimitSurface(*run.bvh, *run.lfs, o).vertices.triangles.size());
}

// RemeshOptions::maxTriangles stops CGAL's refinement from inside (it takes no budget): far
// below the mesh's size it throws RemeshTooLarge, twice above it changes nothing.
TEST(RemeshLimit, StopsTheRefinementAndLeavesALargerOneAlone) {
    const AxisRun& run = axisOf("eight400");
    RemeshOptions o;
    o.eps = 0.5;
    const Remesh free = remeshLimitSurface(*run.bvh, *run.lfs, o);
    const long n = long(free.vertices.triangles.size());
    ASSERT_GT(n, 1000);
    o.maxTriangles = 2 * n;
    const Remesh limited = remeshLimitSurface(*run.bvh, *run.lfs, o);
    EXPECT_EQ(limited.vertices.triangles, free.vertices.triangles);
    o.maxTriangles = n / 10;
    try {
        remeshLimitSurface(*run.bvh, *run.lfs, o);
        ADD_FAILURE() << "a tenth of the mesh's size did not stop it";
    } catch (const RemeshTooLarge& e) {
        // The message names what ran out (the sizes asked for), not a cause it cannot know.
        EXPECT_NE(std::string(e.what()).find("the sizes asked for"), std::string::npos) << e.what();
    }
}

TEST(RemeshOptionsCheck, RejectsBadParameters) {
    const AxisRun& run = axisOf("torus");
    RemeshOptions o;
    o.eps = 0;
    EXPECT_THROW(remeshLimitSurface(*run.bvh, *run.lfs, o), InputError);
    o.eps = 0.5;
    o.facetAngle = 40;
    EXPECT_THROW(remeshLimitSurface(*run.bvh, *run.lfs, o), InputError);
    o.facetAngle = 25;
    o.maxRounds = 0;
    EXPECT_THROW(remeshLimitSurface(*run.bvh, *run.lfs, o), InputError);
}
