// The independent lfs reference (medial/ReferenceMedialAxis.h, sampling/ReferenceCheck.h) and
// what it shows of the pipeline (issue 21): the near-focal radius to a relative accuracy and
// eps-samples that hold against an lfs the pipeline did not compute.
#include "AxisTestUtil.h"
#include "TestUtil.h"
#include "medialoop/medial/ReferenceMedialAxis.h"
#include "medialoop/mesh/LoopLimitPoints.h"
#include "medialoop/pipeline/Pipeline.h"
#include "medialoop/sampling/ReferenceCheck.h"

#include <gtest/gtest.h>

#include <map>
#include <random>

using namespace medialoop;

namespace {

LimitSurface::Options exactOptions() {
    LimitSurface::Options o;
    o.evaluator = LimitSurface::Evaluator::Exact;
    return o;
}

// The run the tests below share: hand480 with the exact evaluator at LEVEL, near-focal radii to 1e-3.
const axistest::AxisRun& exactRun(int level) {
    static std::map<int, axistest::AxisRun> runs;
    auto it = runs.find(level);
    if (it != runs.end()) return it->second;
    MedialSphereOptions o;
    o.nearFocalAccuracy = 1e-3;
    return runs.emplace(level, axistest::runAxis(axistest::namedShape("hand480"), level, o, exactOptions())).first->second;
}
const ReferenceMedialAxis& handReference() {
    static const ReferenceMedialAxis ref = computeReferenceMedialAxis(axistest::namedShape("hand480"));
    return ref;
}

}  // namespace

// Reference limit points and normals are the exact evaluator's at the refined vertices: the
// control vertices (patch corners) and, after one step, the edge midpoints (u, v) = (1/2, 0).
TEST(LoopLimitPoints, AreTheExactLimitSurfaceAtControlVerticesAndEdgeMidpoints) {
    const TriMesh mesh = axistest::namedShape("eight400");
    const LimitSurface s(mesh, exactOptions());
    const LoopLimitPoints l = loopLimitPoints(mesh, long(mesh.points.size()) + 1);
    ASSERT_EQ(l.refinements, 1);
    const double D = s.diameter();
    // Edge vertices follow the control vertices in order of the first face that has the edge.
    std::map<std::pair<int, int>, int> edgeVertex;
    int next = int(mesh.points.size());
    double worstPoint = 0, worstNormal = 0;
    for (int f = 0; f < int(mesh.faces.size()); ++f)
        for (int k = 0; k < 3; ++k) {
            const int a = mesh.faces[f][k], b = mesh.faces[f][(k + 1) % 3];
            const SurfacePoint corner = s.evaluate(f, mltest::cornerUV(k).x(), mltest::cornerUV(k).y());
            worstPoint = std::max(worstPoint, (corner.p - l.points[a]).norm() / D);
            worstNormal = std::max(worstNormal, 1 - corner.normal().dot(l.normals[a]));
            auto [it, fresh] = edgeVertex.emplace(std::minmax(a, b), next);
            if (fresh) ++next;
            const Vec2 uv = mltest::edgeUV(k, 0.5);
            const SurfacePoint mid = s.evaluate(f, uv.x(), uv.y());
            worstPoint = std::max(worstPoint, (mid.p - l.points[it->second]).norm() / D);
            worstNormal = std::max(worstNormal, 1 - mid.normal().dot(l.normals[it->second]));
        }
    EXPECT_LT(worstPoint, 1e-9);
    EXPECT_LT(worstNormal, 1e-9);
}

// One step equals the tests' own Loop subdivision (TestUtil.h), vertex for vertex.
TEST(LoopLimitPoints, OneStepMatchesAnIndependentLoopStep) {
    const TriMesh mesh = mltest::makeBipyramid(7);
    const TriMesh a = loopSubdivideOnce(mesh);
    const mltest::Refined b = mltest::loopStep(mltest::unrefined(mesh));
    ASSERT_EQ(a.points.size(), b.mesh.points.size());
    // Same control vertices first; the edge vertices as a set (numbered differently).
    for (std::size_t i = 0; i < mesh.points.size(); ++i) EXPECT_LT((a.points[i] - b.mesh.points[i]).norm(), 1e-14);
    for (std::size_t i = mesh.points.size(); i < a.points.size(); ++i) {
        double best = 1e300;
        for (std::size_t j = mesh.points.size(); j < b.mesh.points.size(); ++j) best = std::min(best, (a.points[i] - b.mesh.points[j]).norm());
        EXPECT_LT(best, 1e-14);
    }
}

TEST(PointSetBalls, LargestTangentBallIsTheBruteForceMinimum) {
    std::mt19937 rng(5);
    std::normal_distribution<double> g;
    std::vector<Vec3> pts;
    for (int i = 0; i < 3000; ++i) {
        const Vec3 v(g(rng), g(rng), 0.3 * g(rng));
        pts.push_back(v.normalized() * (1 + 0.05 * g(rng)));
    }
    const PointSetBalls balls(pts);
    for (int i = 0; i < 200; ++i) {
        const Vec3 p = pts[std::size_t(i)], d = -p.normalized();
        double brute = std::numeric_limits<double>::infinity();
        for (const Vec3& q : pts) {
            const Vec3 w = q - p;
            if (w.dot(d) > 0) brute = std::min(brute, w.squaredNorm() / (2 * w.dot(d)));
        }
        EXPECT_NEAR(balls.largestTangentBall(p, d, 10.0), brute, 1e-12 * brute) << i;
    }
}

// Issue 21: a focal sphere was accepted when no point lay deeper than tau inside; next to the
// foot point that lets its ball hold surface points and its radius run 15 % too large (23 % in
// lfs at level 8 before the near-foot bound). Against the largest ball empty of 229k exact
// limit points (which, slipping between them, is if anything larger than the true one): within
// 1 % away from EVs (measured 0.47 %), within 10 % at the EV foot points themselves (measured
// 8.3 %; the 1e-3 is not reached there yet, see the note on issue 21).
TEST(NearFocalSpheres, RadiusWithinOnePercentOfTheLargestEmptyBallAwayFromEvs) {
    const axistest::AxisRun& r = exactRun(4);
    const ReferenceMedialAxis& ref = handReference();
    int focal = 0;
    double worst = 0, worstAtEv = 0;
    for (std::size_t i = 0; i < r.foot.vertices.size(); ++i)
        for (int side : {-1, 1}) {
            const MedialSphere& m = (side < 0 ? r.spheres.inner : r.spheres.outer)[i];
            if (m.status != SphereStatus::Focal) continue;
            ++focal;
            const Vec3 p = r.foot.vertices[i].geom.p, d = double(side) * r.foot.vertices[i].geom.normal();
            const double empty = ref.limitPoints->largestTangentBall(p, d, 2 * m.radius + r.surface->diameter());
            const SurfaceSample& f = r.foot.vertices[i];
            const PatchInfo& info = r.surface->patch(f.patch);
            const double w[3] = {1 - f.u - f.v, f.u, f.v};
            bool atEv = false;
            for (int k = 0; k < 3; ++k) atEv = atEv || (info.cornerExtraordinary[k] && w[k] == 1.0);
            (atEv ? worstAtEv : worst) = std::max(atEv ? worstAtEv : worst, m.radius / empty - 1);
        }
    EXPECT_GT(focal, 100);
    EXPECT_LT(worst, 1e-2) << focal << " focal spheres";
    EXPECT_LT(worstAtEv, 0.1);
}

// lfs from the level-8 soups (the pipeline's: graded toward singular EVs, exact evaluator, no
// margin) against the reference at its 229k points: nowhere 10 % above.
// (Before the near-foot bound: 2,896 points above 1.1, max 1.23.)
TEST(ReferenceCheck, LfsAtLevelEightNowhereTenPercentAboveTheReference) {
    PipelineParams p;
    p.meshPath = mltest::asset("hand480.off");
    p.level = 8;
    p.evaluator = LimitSurface::Evaluator::Exact;
    p.nearFocalAccuracy = 1e-3;
    p.lfsErrorTarget = 0;
    p.computeSampling = false;
    p.useCache = false;
    const auto r = runPipeline(p, nullptr, {}, nullptr);
    ASSERT_TRUE(r->error.empty()) << r->error;
    const ReferenceCheck c = checkAgainstReference(handReference(), {}, 1.0, 1e-3 * r->surface->diameter(), r->lfs.get());
    EXPECT_GT(c.points, 200000);
    EXPECT_EQ(c.lfsOverTenPercent, 0) << "max " << c.lfsRatioMax;  // measured max 1.074
    EXPECT_LT(c.lfsRatioQ99, 1.05);                                 // measured 1.009
}

// The check itself: a sample set that covers nothing is all violations; the reference's own
// points are an eps-sample for every eps.
TEST(ReferenceCheck, CountsViolationsByTheDefinition) {
    const ReferenceMedialAxis& ref = handReference();
    const ReferenceCheck none = checkAgainstReference(ref, {Vec3(1e3, 0, 0)}, 1.0, 0.0);
    EXPECT_EQ(none.violations, none.points);
    const ReferenceCheck all = checkAgainstReference(ref, ref.surface.points, 0.01, 0.0);
    EXPECT_EQ(all.violations, 0);
    EXPECT_EQ(all.ratioMax, 0.0);
}

namespace {
std::shared_ptr<const PipelineResult> bunnySampling(double target) {
    PipelineParams p;
    p.meshPath = mltest::asset("bunny440.off");
    p.eps = 0.5;
    p.useCache = false;
    p.lfsErrorTarget = target;
    p.nearFocalAccuracy = 1e-3;
    auto r = runPipeline(p, nullptr, {}, nullptr);
    EXPECT_TRUE(r->error.empty()) << r->error;
    return r;
}
}  // namespace

// Issue 21, cause 2: bunny440's thin ears are under-resolved at l = 4 (lfs up to 1.42 lfs_ref)
// and the tight eps = 0.5 sampling, proven against that lfs, misses the true condition at 4
// reference points. The error estimate sees it (eta over 0.1 on the uniform soups), the
// refinement brings it down, and the sampling proven against lfs / (1 + eta) has none.
TEST(LfsRefinement, ThinFeaturesGetAnHonestLfsAndAnEpsSampleAgainstTheReference) {
    const auto plain = bunnySampling(0);
    const auto refined = bunnySampling(0.02);
    ASSERT_TRUE(plain->eps && refined->eps && refined->lfsRefinement);
    const ReferenceMedialAxis ref = computeReferenceMedialAxis(plain->mesh->mesh);
    auto points = [](const EpsSampling& e) {
        std::vector<Vec3> q;
        for (const auto& s : e.samples) q.push_back(s.p);
        return q;
    };
    const ReferenceCheck before = checkAgainstReference(ref, points(*plain->eps), 0.5, plain->eps->singularRadius, plain->lfs.get());
    const ReferenceCheck after = checkAgainstReference(ref, points(*refined->eps), 0.5, refined->eps->singularRadius, refined->lfs.get());
    const LfsRefinement& e = *refined->lfsRefinement;
    EXPECT_GT(before.violations, 0);  // the failure this fixes (measured 4)
    EXPECT_GT(e.etaBefore, 0.1);      // measured 0.43
    EXPECT_LT(e.eta, 0.5 * e.etaBefore);
    EXPECT_EQ(after.violations, 0) << "max d/lfs_ref " << after.ratioMax;
    EXPECT_LT(after.lfsOverTenPercent, before.lfsOverTenPercent / 3);  // measured 4,075 -> 673
    EXPECT_NEAR(refined->lfs->margin(), 1 + e.eta, 1e-15);
    // Cost follows the thin parts: a minority of the patches is refined.
    long refinedPatches = 0;
    for (int l : e.patchLevel) refinedPatches += l > 4;
    EXPECT_GT(refinedPatches, 0);
    EXPECT_LT(refinedPatches, long(e.patchLevel.size()) / 2);
    // More triangles, within the 25 %.
    EXPECT_LT(double(refined->eps->triangles.size()), 1.25 * double(plain->eps->triangles.size()));
}

TEST(LfsRefinement, OddLevelsUseTheirPrimeFactorAndBadTargetsAreOneLineErrors) {
    PipelineParams p;
    p.meshPath = mltest::asset("eight400.off");
    p.useCache = false;
    p.computeSampling = false;
    p.lfsErrorTarget = 0.02;
    p.level = 3;  // the level-1 vertices (control vertices) inside it: P = 3
    auto r = runPipeline(p, nullptr, {}, nullptr);
    ASSERT_TRUE(r->error.empty()) << r->error;
    ASSERT_TRUE(r->lfsRefinement);
    EXPECT_GT(r->lfsRefinement->pointsEstimated, 0);
    EXPECT_GT(r->lfsRefinement->etaBefore, r->lfsRefinement->eta);
    p.level = 1;  // nothing coarser: no estimate, no margin
    r = runPipeline(p, nullptr, {}, nullptr);
    EXPECT_FALSE(r->lfsRefinement);
    EXPECT_EQ(r->lfs->margin(), 1.0);
    p.level = 4;
    p.lfsErrorTarget = 1.5;
    EXPECT_NE(runPipeline(p, nullptr, {}, nullptr)->error.find("lfs error target"), std::string::npos);
}
