// The tight eps-criterion (docs/EPS_CRITERION.md) checked by its consequences: its certified
// maximisation bounds what dense sampling finds, its samplings are eps-samples on an
// independent finer tessellation, never larger than the seed's, and really tighter (the
// largest measured d(p, Q)/lfs(p) is at least eps / 2, where the seed's stays near 0.3 eps).
#include "AxisTestUtil.h"
#include "medialoop/base/Errors.h"
#include "medialoop/mesh/ShapeGenerators.h"
#include "medialoop/sampling/CoveringRadius.h"
#include "medialoop/sampling/EpsAnalysis.h"
#include "medialoop/sampling/EpsSampling.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>

using namespace axistest;

namespace {

constexpr int kFootLevel = 3;  // as test_eps_sampling.cpp: coarse medial axis, for speed

const AxisRun& axisOf(const std::string& name) { return sharedAxis(name, kFootLevel); }

EpsSampling sample(const AxisRun& run, double eps, EpsCriterion c) {
    EpsSamplingOptions o;
    o.eps = eps;
    o.criterion = c;
    return computeEpsSampling(*run.surface, *run.lfs, o);
}

double seconds(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

// The flat triangle's covering radius against a dense barycentric grid.
TEST(TightCriterion, TriangleCoveringRadiusIsTheLargestNearestCornerDistance) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int trial = 0; trial < 200; ++trial) {
        const Vec3 p[3] = {Vec3(u(rng), u(rng), u(rng)), Vec3(u(rng), u(rng), u(rng)), Vec3(u(rng), u(rng), u(rng))};
        const double R = triangleCoveringRadius(p[0], p[1], p[2]);
        double dense = 0;
        const int n = 200;
        for (int i = 0; i <= n; ++i)
            for (int j = 0; i + j <= n; ++j) {
                const Vec3 x = (double(i) * p[0] + double(j) * p[1] + double(n - i - j) * p[2]) / n;
                dense = std::max(dense, std::min({(x - p[0]).norm(), (x - p[1]).norm(), (x - p[2]).norm()}));
            }
        EXPECT_GE(R, dense * (1 - 1e-12));
        EXPECT_LE(R, dense * 1.01 + 1e-12) << "trial " << trial;  // exact, up to the grid
    }
}

// The certificate bounds what a dense sampling of the sub-patch finds: covering radius and
// d(p, A) - eps lfs(p), on sub-triangles of several sizes of every tenth patch.
TEST(TightCriterion, CertifiedBoundsDominateDenseSampling) {
    const AxisRun& run = axisOf("eight400");
    const LimitSurface& s = *run.surface;
    const double eps = 0.5;
    long covered = 0, tested = 0;
    for (int k = 0; k < s.numPatches(); k += 10)
        for (double size : {1.0, 0.5, 0.25, 0.125}) {
            const Vec2 a(0.1 * (1 - size), 0.05 * (1 - size)), b = a + Vec2(size, 0), c = a + Vec2(0, size);
            const Vec3 A[3] = {s.position(k, a.x(), a.y()), s.position(k, b.x(), b.y()), s.position(k, c.x(), c.y())};
            const double rho = coveringRadius(s, k, a, b, c);
            CertifiedMax m;
            const bool ok = epsCovered(s, *run.lfs, k, a, b, c, eps, {}, &m);
            double rhoDense = 0, gDense = -1e300;
            const int n = 48;
            for (int i = 0; i <= n; ++i)
                for (int j = 0; i + j <= n; ++j) {
                    const Vec2 x = a + (double(i) / n) * (b - a) + (double(j) / n) * (c - a);
                    const Vec3 p = s.position(k, x.x(), x.y());
                    const double d = std::min({(p - A[0]).norm(), (p - A[1]).norm(), (p - A[2]).norm()});
                    rhoDense = std::max(rhoDense, d);
                    gDense = std::max(gDense, d - eps * run.lfs->lfs(p));
                }
            EXPECT_GE(rho, rhoDense) << "patch " << k << " size " << size;
            EXPECT_LE(rho, 1.5 * rhoDense) << "patch " << k << " size " << size;  // and not wildly loose
            EXPECT_GE(m.upper, gDense) << "patch " << k << " size " << size;
            EXPECT_LE(m.lower, m.upper) << "patch " << k << " size " << size;
            if (ok) {
                EXPECT_LT(gDense, 0);
            }
            covered += ok;
            ++tested;
        }
    std::printf("%ld of %ld sub-patches eps-covered at eps = %.2f\n", covered, tested, eps);
    EXPECT_GT(covered, 0);
    EXPECT_LT(covered, tested);
}

struct TightCase {
    const char* shape;
    double eps;
    int analysisLevel;  // odd: the check points are never the dyadic samples themselves
};

class TightCriterionCase : public ::testing::TestWithParam<TightCase> {};

TEST_P(TightCriterionCase, IsEpsSamplingNoLargerThanTheSeedsAndTighter) {
    const TightCase c = GetParam();
    const AxisRun& run = axisOf(c.shape);
    auto t0 = std::chrono::steady_clock::now();
    const EpsSampling seed = sample(run, c.eps, EpsCriterion::Seed);
    const double tSeed = seconds(t0);
    t0 = std::chrono::steady_clock::now();
    const EpsSampling tight = sample(run, c.eps, EpsCriterion::Tight);
    const double tTight = seconds(t0);
    const EpsAnalysis an = analyzeEpsSampling(*run.surface, tight, *run.lfs, c.analysisLevel);
    const EpsAnalysis anSeed = analyzeEpsSampling(*run.surface, seed, *run.lfs, c.analysisLevel);
    std::printf("%s eps = %.2f: seed %zu samples, %zu triangles (%.2f s), ratio max %.4f = %.3f eps; tight %zu "
                "samples, %zu triangles (%.2f s), ratio max %.4f = %.3f eps, violations %ld (%zu check points); "
                "%.2fx fewer triangles\n",
                c.shape, c.eps, seed.samples.size(), seed.triangles.size(), tSeed, anSeed.maxRatio,
                anSeed.maxRatio / c.eps, tight.samples.size(), tight.triangles.size(), tTight, an.maxRatio,
                an.maxRatio / c.eps, an.violations, an.points.size(),
                double(seed.triangles.size()) / double(tight.triangles.size()));
    EXPECT_EQ(tight.criterion, EpsCriterion::Tight);
    EXPECT_EQ(tight.depthCapped, 0);
    EXPECT_EQ(an.violations, 0);
    EXPECT_EQ(anSeed.violations, 0);
    EXPECT_LT(an.maxRatio, c.eps);
    // Tighter than the seed's, and not by accident: at least eps / 2 somewhere.
    EXPECT_GE(an.maxRatio, 0.5 * c.eps);
    EXPECT_GT(an.maxRatio, anSeed.maxRatio);
    // Never more: the tight test accepts every sub-patch the seed's accepts, so its samples are
    // a subset of the seed's.
    EXPECT_LE(tight.samples.size(), seed.samples.size());
    EXPECT_LE(tight.triangles.size(), seed.triangles.size());
    std::vector<Vec3> pts;
    for (const auto& smp : seed.samples) pts.push_back(smp.p);
    const PointIndex index(pts);
    const double D = run.surface->diameter();
    long missing = 0;
    for (const auto& smp : tight.samples) missing += !(index.nearestDistance(smp.p) <= 1e-12 * D);
    EXPECT_EQ(missing, 0);
    // The delta-disk bookkeeping is the seed's.
    EXPECT_EQ(tight.singularRadius, seed.singularRadius);
    EXPECT_EQ(tight.singularVertices, seed.singularVertices);
}

std::string tightName(const ::testing::TestParamInfo<TightCase>& info) {
    std::string e = std::to_string(info.param.eps);
    e.erase(e.find_last_not_of('0') + 1);
    std::replace(e.begin(), e.end(), '.', '_');
    return std::string(info.param.shape) + "_eps" + e;
}

INSTANTIATE_TEST_SUITE_P(Shapes, TightCriterionCase,
                         ::testing::Values(TightCase{"eight400", 1.0, 25}, TightCase{"eight400", 0.5, 25},
                                           TightCase{"eight400", 0.25, 25}, TightCase{"hand480", 1.0, 25},
                                           TightCase{"hand480", 0.5, 25}, TightCase{"torus24x12", 1.0, 25},
                                           TightCase{"torus24x12", 0.5, 25}, TightCase{"torus24x12", 0.25, 25}),
                         tightName);

// Both criteria by name, as the CLI's --criterion.
TEST(TightCriterion, CriterionNamesRoundTrip) {
    for (EpsCriterion c : {EpsCriterion::Seed, EpsCriterion::Tight}) EXPECT_EQ(parseEpsCriterion(toString(c)), c);
    EXPECT_THROW(parseEpsCriterion("loose"), InputError);
    EXPECT_EQ(EpsSamplingOptions{}.criterion, EpsCriterion::Tight);
}

// The assumption of docs/EPS_CRITERION.md made visible: the sampling decided with the l = 3
// oracle, checked against the l = 5 one (an independent, finer medial axis). A measurement, not
// a guarantee (run with --gtest_also_run_disabled_tests).
TEST(TightCriterion, DISABLED_AgainstAFinerOracle) {
    const AxisRun& run = axisOf("eight400");
    const AxisRun fine = runAxis(namedShape("eight400"), 5);
    for (double eps : {1.0, 0.5})
        for (EpsCriterion c : {EpsCriterion::Seed, EpsCriterion::Tight}) {
            const EpsSampling s = sample(run, eps, c);
            const EpsAnalysis own = analyzeEpsSampling(*run.surface, s, *run.lfs, 25);
            const EpsAnalysis ref = analyzeEpsSampling(*run.surface, s, *fine.lfs, 25);
            std::printf("eight400 eps = %.2f %s: ratio max %.3f eps (own oracle, %ld violations), %.3f eps (l = 5 "
                        "oracle, %ld violations)\n",
                        eps, toString(c), own.maxRatio / eps, own.violations, ref.maxRatio / eps, ref.violations);
        }
}
