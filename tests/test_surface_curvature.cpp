// Curvature of the limit surface from the evaluator's derivatives (surface/SurfaceCurvature.h):
// a sphere-like limit surface has K = 1/R^2, H = 1/R and equal principal curvatures, with R
// its local radius; a torus's Gaussian curvature is positive on the outer equator and negative
// on the inner one, with the analytic torus's values; the pipeline hands it to viewers per
// display vertex.
#include "medialoop/mesh/ShapeGenerators.h"
#include "medialoop/pipeline/Pipeline.h"
#include "medialoop/surface/LimitSurface.h"
#include "medialoop/surface/SurfaceCurvature.h"
#include "medialoop/surface/Tessellation.h"

#include "medialoop/mesh/MeshIO.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

using namespace medialoop;

namespace {

// Integral of K dA over the display tessellation (vertex values, one third of each
// triangle's area per corner): 4 pi (1 - genus) by Gauss-Bonnet.
double totalGaussianCurvature(const Tessellation& t, const std::vector<SurfaceCurvature>& c) {
    double sum = 0;
    for (const Tri& tri : t.triangles) {
        const Vec3 &a = t.vertices[std::size_t(tri[0])].geom.p, &b = t.vertices[std::size_t(tri[1])].geom.p,
                   &d = t.vertices[std::size_t(tri[2])].geom.p;
        const double area = 0.5 * (b - a).cross(d - a).norm();
        for (int k = 0; k < 3; ++k) sum += area / 3 * c[std::size_t(tri[std::size_t(k)])].gaussian;
    }
    return sum;
}

// The limit surface of a level-3 icosphere is round to within the unevenness of its control
// net (the geodesic sphere's triangles differ in shape, and the Loop limit is round only to
// within ~16 % in K, at any level of the icosphere): K R^2 and H R are near 1 with R the
// local radius, both principal curvatures positive, and Gauss-Bonnet gives 4 pi. The two
// evaluators agree away from the 12 valence-5 EVs; at the EVs (control vertices 0..11) the
// exact evaluator's tangent plane degenerates (du x dv = 0): no curvature there.
TEST(SurfaceCurvature, SphereLikeLimitSurfaceHasCurvatureOneOverRSquared) {
    const TriMesh control = makeIcosphere(3);
    std::vector<std::vector<SurfaceCurvature>> byEvaluator;
    for (const auto evaluator : {LimitSurface::Evaluator::Bfr, LimitSurface::Evaluator::Exact}) {
        SCOPED_TRACE(LimitSurface::toString(evaluator));
        LimitSurface::Options o;
        o.evaluator = evaluator;
        const LimitSurface s(control, o);
        const Tessellation t = tessellate(s, 4);
        const std::vector<SurfaceCurvature> c = tessellationCurvature(t);
        ASSERT_EQ(c.size(), t.vertices.size());
        double worstK = 0, worstH = 0, sumK = 0, area = 0;
        for (std::size_t i = 0; i < c.size(); ++i) {
            if (i < 12 && evaluator == LimitSurface::Evaluator::Exact) {
                EXPECT_FALSE(c[i].valid) << "the exact evaluator at EV " << i;
                continue;
            }
            ASSERT_TRUE(c[i].valid) << "vertex " << i;
            EXPECT_GT(c[i].kMin, 0) << "convex: both principal curvatures positive, vertex " << i;
            EXPECT_LE(c[i].kMin, c[i].kMax);
            const Vec3& p = t.vertices[i].geom.p;
            const double R = p.norm();  // the limit surface is centred at 0
            sumK += c[i].gaussian * R * R;
            area += 1;
            // Within 0.25 rad of a valence-5 EV the Loop surface bulges (K R^2 up to 1.32 at it).
            double nearestEv = 10;
            for (std::size_t e = 0; e < 12; ++e)
                nearestEv = std::min(nearestEv, std::acos(std::clamp(p.normalized().dot(control.points[e].normalized()), -1.0, 1.0)));
            if (nearestEv < 0.25) continue;
            worstK = std::max(worstK, std::abs(c[i].gaussian * R * R - 1));
            worstH = std::max(worstH, std::abs(c[i].mean * R - 1));
        }
        EXPECT_LT(worstK, 0.2) << "K R^2 - 1 away from the EVs";
        EXPECT_LT(worstH, 0.1) << "H R - 1 away from the EVs (mean curvature positive with the outward normal)";
        EXPECT_NEAR(sumK / area, 1.0, 0.02) << "mean of K R^2";
        if (evaluator == LimitSurface::Evaluator::Bfr) {
            EXPECT_NEAR(totalGaussianCurvature(t, c), 4 * M_PI, 0.01 * 4 * M_PI) << "Gauss-Bonnet, genus 0";
        }
        byEvaluator.push_back(c);
    }
    double worstDiff = 0;
    for (std::size_t i = 12; i < byEvaluator[0].size(); ++i)
        worstDiff = std::max(worstDiff, std::abs(byEvaluator[0][i].mean - byEvaluator[1][i].mean));
    EXPECT_LT(worstDiff, 0.05) << "Bfr and exact mean curvature away from the EVs";
}

// Torus (R, r) = (3, 1) around z: K = cos(phi) / (r (R + r cos(phi))), +1/4 on the outer
// equator, -1/2 on the inner one; H = (R + 2 r cos(phi)) / (2 r (R + r cos(phi))) > 0.
TEST(SurfaceCurvature, TorusOuterEquatorPositiveInnerNegative) {
    const LimitSurface s(makeTorus(3, 1, 48, 24));
    const Tessellation t = tessellate(s, 4);
    const std::vector<SurfaceCurvature> c = tessellationCurvature(t);
    int outer = 0, inner = 0;
    for (std::size_t i = 0; i < c.size(); ++i) {
        const Vec3& p = t.vertices[i].geom.p;
        ASSERT_TRUE(c[i].valid);
        EXPECT_GT(c[i].mean, 0) << "the torus's mean curvature is positive everywhere for R > 2r";
        const double rho = std::hypot(p.x(), p.y());
        if (std::abs(p.z()) > 0.02) continue;
        if (rho > 3.5) {
            ++outer;
            EXPECT_GT(c[i].gaussian, 0);
            EXPECT_NEAR(c[i].gaussian, 1.0 / (rho - 3.0) / rho, 0.03) << "outer equator, rho " << rho;
        } else if (rho < 2.5) {
            ++inner;
            EXPECT_LT(c[i].gaussian, 0);
            EXPECT_NEAR(c[i].gaussian, -1.0 / (3.0 - rho) / rho, 0.06) << "inner equator, rho " << rho;
        }
    }
    EXPECT_GT(outer, 20);
    EXPECT_GT(inner, 20);
    EXPECT_NEAR(totalGaussianCurvature(t, c), 0.0, 0.05) << "Gauss-Bonnet, genus 1";
}

TEST(SurfaceCurvature, PipelineGivesItPerDisplayVertex) {
    const auto dir = std::filesystem::temp_directory_path() / "medialoop-curvature-test";
    std::filesystem::create_directories(dir);
    const std::string mesh = (dir / "icosphere.obj").string();
    writeObj(mesh, makeIcosphere(2));
    PipelineParams p;
    p.meshPath = mesh;
    p.computeAxis = false;
    p.displayLevel = 3;
    const auto r = runPipeline(p, nullptr, {}, nullptr);
    ASSERT_TRUE(r->error.empty()) << r->error;
    ASSERT_TRUE(r->display && r->displayCurvature);
    EXPECT_EQ(r->displayCurvature->size(), r->display->vertices.size());
    // A rerun on the same display tessellation shares it.
    const auto again = runPipeline(p, r, {}, nullptr);
    EXPECT_EQ(again->displayCurvature, r->displayCurvature);
}

}  // namespace
