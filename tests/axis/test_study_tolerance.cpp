// `medialoop study tolerance` (seed ch. 5.1.1, Figs. 5.1-5.3) and the radius sensitivity of
// Eq. 5.2: |grad_q R| against a finite-difference gradient of R(q); the medial points at the
// lifted control vertices approach their m = reference solution as m grows, each within a
// small multiple of tau (1 + |grad R|); bad exponent lists are refused before anything runs.
#include "AxisTestUtil.h"
#include "support/Cli.h"

#include "medialoop/medial/RadiusSensitivity.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

using namespace medialoop;
using namespace axistest;
using namespace mltest;

TEST(RadiusSensitivity, MatchesTheFiniteDifferenceGradientOfEq51) {
    // Foot point at the origin, outward normal +z; the inner sphere's centre lies along -z.
    SurfaceSample foot;
    foot.geom.p = Vec3::Zero();
    foot.geom.du = Vec3::UnitX();
    foot.geom.dv = Vec3::UnitY();
    const Vec3 n(0, 0, -1);  // toward the inner centre
    auto radius = [&](const Vec3& q) { return (q - foot.geom.p).squaredNorm() / (2 * std::abs(n.dot(q - foot.geom.p))); };
    for (const Vec3& q : {Vec3(1.0, 0.0, -0.5), Vec3(0.3, 0.2, -0.01), Vec3(2.0, -1.0, -1.5), Vec3(0.05, 0.0, -1e-4)}) {
        MedialSphere m;
        m.radius = radius(q);
        m.centre = foot.geom.p + m.radius * n;
        m.touch = q;
        m.status = SphereStatus::Converged;
        // Central differences of R(q) = |q - p|^2 / (2 |n.(q - p)|) (Eq. 5.1).
        Vec3 g;
        for (int k = 0; k < 3; ++k) {
            const double h = 1e-6 * std::abs(n.dot(q));
            Vec3 e = Vec3::Zero();
            e[k] = h;
            g[k] = (radius(q + e) - radius(q - e)) / (2 * h);
        }
        EXPECT_NEAR(radiusGradient(m, foot, -1), g.norm(), 1e-5 * g.norm()) << q.transpose();
        // The sphere does touch q: |c - q| = R.
        EXPECT_NEAR((m.centre - q).norm(), m.radius, 1e-12 * m.radius);
    }
    // Close to the foot point and the tangent plane the gain explodes (Fig. 5.1).
    MedialSphere flat;
    flat.touch = Vec3(0.01, 0, -1e-6);
    flat.radius = radius(flat.touch);
    EXPECT_GT(radiusGradient(flat, foot, -1), 1e3);
    flat.status = SphereStatus::Focal;
    EXPECT_EQ(radiusGradient(flat, foot, -1), 0.0);
}

TEST(StudyToleranceCli, MedialPointsConvergeAsTheToleranceShrinks) {
    TempDir tmp;
    const CliResult r = runCli("-q study tolerance " + shellQuote(asset("hand480.off")) +
                               " --tol-exps 3..9 --reference-exp 12 --start-level 8 --no-plots -o " +
                               shellQuote(tmp.str("out")));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto rows = lines(slurp(tmp.path / "out" / "tolerance.csv"));
    ASSERT_EQ(rows.size(), 1u + 7);
    EXPECT_EQ(rows[0], "tol_exp,tau_over_D,pairs,rmse,rmse_inner,rmse_outer,max,median,p90,singular_pairs,rmse_nonsingular,"
                       "max_nonsingular,within_10_tau_gain,seconds");
    std::vector<std::vector<double>> v;
    for (std::size_t i = 1; i < rows.size(); ++i) v.push_back(numbers(rows[i], ','));
    for (std::size_t i = 0; i < v.size(); ++i) {
        EXPECT_EQ(v[i][0], 3.0 + double(i));
        EXPECT_EQ(v[i][2], 414.0);  // 226 inner + the 188 bounded outer spheres
        EXPECT_GT(v[i][9], 10.0);  // hand480's singular EVs: their radius has no limit (-> 0 with tau)
        // Each m: away from singular EVs at least 99% of the medial points lie within
        // 10 tau (1 + |grad R|) of the reference.
        EXPECT_GE(v[i][12], 0.99) << "m = " << v[i][0];
        EXPECT_GT(v[i][3], 0.0);
    }
    // Away from singular EVs the RMSE falls with m, by over two decades from m = 3 to 9, and
    // the median (all spheres) with every step.
    for (std::size_t i = 1; i < v.size(); ++i) EXPECT_LT(v[i][10], v[i - 1][10]) << "m = " << v[i][0];
    for (std::size_t i = 1; i < v.size(); ++i) EXPECT_LT(v[i][7], v[i - 1][7]) << "m = " << v[i][0];
    EXPECT_LT(v.back()[10], 1e-2 * v.front()[10]);
    for (std::size_t i = 1; i < v.size(); ++i) EXPECT_LT(v[i][8], v[i - 1][8]) << "m = " << v[i][0];  // p90
    EXPECT_LT(v.back()[7], 1e-6 * v.front()[7]);
    const auto pts = lines(slurp(tmp.path / "out" / "tolerance_points.csv"));
    EXPECT_EQ(pts[0], "tol_exp,vertex,side,status,deviation,radius_gradient");
    EXPECT_EQ(pts.size(), 1 + std::size_t(v[0][2]) * 7);
    const auto j = nlohmann::json::parse(slurp(tmp.path / "out" / "summary.json"));
    EXPECT_EQ(j["control_vertices"], 226);
    EXPECT_GT(j["radius_gradient_max"].get<double>(), 1.0);
}

TEST(StudyToleranceCli, BadExponentsAreRefusedAndNothingIsWritten) {
    TempDir tmp;
    for (const char* args : {"--tol-exps 3..16", "--tol-exps 0,3", "--tol-exps 9,5", "--tol-exps \"\"",
                             "--tol-exps 3..15 --reference-exp 12", "--tol-exps 9..3", "--tol-exps 3,a"}) {
        const CliResult bad = runCli("study tolerance " + shellQuote(asset("hand480.off")) + " " + args + " -o " +
                                     shellQuote(tmp.str("bad")));
        EXPECT_EQ(bad.exitCode, 2) << args;
        EXPECT_EQ(lines(bad.err).size(), 1u) << args << ": " << bad.err;
        EXPECT_FALSE(fs::exists(tmp.path / "bad")) << args;
    }
}
