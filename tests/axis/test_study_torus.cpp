// `medialoop study torus` (seed ch. 5.2.3, Figs. 5.9, 5.11) and its 2D baseline: the Loop limit
// surface of a regular torus triangulation lies inside the torus by the box spline's
// second-moment offset -(h_u^2 (R + r cos v) cos v + h_v^2 r) / 6 (medial/TorusStudy.h), and
// its inner MA's x-z section is the short segment that offset predicts, near the circle of
// radius R; the shrinking circle on a polygon recovers the medial axis of a circle and an
// ellipse.
#include "AxisTestUtil.h"
#include "support/Cli.h"

#include "medialoop/base/Errors.h"
#include "medialoop/medial/ShrinkingCircle2d.h"
#include "medialoop/medial/TorusStudy.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

using namespace medialoop;
using namespace axistest;
using namespace mltest;


TEST(ShrinkingCircle2d, CircleCentreAndEllipseMajorAxis) {
    std::vector<Vec2> circle, ellipse;
    const int n = 512;
    for (int k = 0; k < n; ++k) {
        const double t = 2 * M_PI * k / n;
        circle.emplace_back(0.5 + std::cos(t), -0.25 + std::sin(t));
        ellipse.emplace_back(2 * std::cos(t), std::sin(t));
    }
    for (const auto& c : shrinkingCircles2d(circle, 1e-12)) {
        EXPECT_LT((c.centre - Vec2(0.5, -0.25)).norm(), 1e-9);
        EXPECT_NEAR(c.radius, 1.0, 1e-9);
    }
    // Ellipse a = 2, b = 1: the medial axis is the segment |x| <= (a^2 - b^2) / a = 1.5, y = 0;
    // reversing the polygon's orientation changes nothing.
    std::vector<Vec2> reversed(ellipse.rbegin(), ellipse.rend());
    const auto a = shrinkingCircles2d(ellipse, 1e-12), b = shrinkingCircles2d(reversed, 1e-12);
    double worst = 0, reach = 0;
    for (const auto& c : a) {
        worst = std::max(worst, std::abs(c.centre.y()));
        reach = std::max(reach, std::abs(c.centre.x()));
        EXPECT_LE(std::abs(c.centre.x()), 1.5 + 1e-3);
    }
    EXPECT_LT(worst, 2e-3);
    EXPECT_GT(reach, 1.4);
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_LT((a[i].centre - b[n - 1 - i].centre).norm(), 1e-9);
    EXPECT_THROW(shrinkingCircles2d({Vec2(0, 0), Vec2(1, 0)}, 1e-12), InputError);
}

TEST(TorusStudy, LoopOffsetIsNegativeEverywhereForTheSeedsTorus) {
    // TORUS128x64: between -(4 h_u^2 + h_v^2) / 6 at the outer and -(h_v^2 - 2 h_u^2) / 6 at
    // the inner equator, h = 2 pi / n.
    const double hu2 = std::pow(2 * M_PI / 128, 2), hv2 = std::pow(2 * M_PI / 64, 2);
    EXPECT_NEAR(loopTorusOffset(3, 1, 128, 64, 0), -(4 * hu2 + hv2) / 6, 1e-15);
    EXPECT_NEAR(loopTorusOffset(3, 1, 128, 64, M_PI), -(hv2 - 2 * hu2) / 6, 1e-15);
    for (int k = 0; k < 360; ++k) EXPECT_LT(loopTorusOffset(3, 1, 128, 64, k * M_PI / 180), -7e-4);
    EXPECT_NEAR(torusSignedDistance(Vec3(4.5, 0, 0), 3, 1), 0.5, 1e-15);
    EXPECT_NEAR(torusSignedDistance(Vec3(0, -3, 0.5), 3, 1), -0.5, 1e-15);
}

TEST(StudyTorusCli, LimitSurfaceInsideByTheLoopOffsetAndInnerMaNearTheCircle) {
    TempDir tmp;
    const CliResult r = runCli("-q study torus --u 64 --v 32 --level 2 --samples 512 --start-level 8 --no-plots -o " +
                               shellQuote(tmp.str("out")));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto rows = lines(slurp(tmp.path / "out" / "torus_section.csv"));
    ASSERT_EQ(rows[0], "k,angle_deg,x,z,distance,predicted");
    ASSERT_EQ(rows.size(), 1u + 512);
    double predMax = 0, worst = 0;
    for (std::size_t i = 1; i < rows.size(); ++i) {
        const auto v = numbers(rows[i], ',');
        EXPECT_LT(v[4], 0.0) << "sample " << v[0] << " lies outside the torus";
        EXPECT_NEAR(std::hypot(v[2] - 3, v[3]), 1 + v[4], 1e-9);  // the sample is on its ray, at that distance
        predMax = std::max(predMax, std::abs(v[5]));
        worst = std::max(worst, std::abs(v[4] - v[5]));
    }
    // 64 x 32: the offset is between -0.0128 and -0.0032; the measured one agrees to within
    // 5% of its largest value (the O(h^4) terms).
    EXPECT_NEAR(predMax, (4 * std::pow(2 * M_PI / 64, 2) + std::pow(2 * M_PI / 32, 2)) / 6, 1e-12);
    EXPECT_LT(worst, 0.05 * predMax);

    // The inner MA. Every converged smooth sphere's centre, in its meridian half-plane, lies
    // within 2% of the segment's offset from the predicted segment x = R - h_u^2 R / 6,
    // |z| <= h_u^2 r / 3 (its second touch point is on the far side of the tube), and so does
    // every medial point of the shrinking ball on the samples. The focal spheres (at the
    // control vertices: the box spline's curvature there is higher than the section's by
    // O(h^2), a ripple of the grid's period) reach out to their centres of curvature: the soup's
    // x-z section stays within 0.75 |shift| of the segment, a band of the same O(h^2) size,
    // and away from the analytic circle's point (R, 0) by more than half the shift.
    const TorusMedialSegment seg = loopTorusMedialSegment(3, 1, 64, 32);
    const auto j = nlohmann::json::parse(slurp(tmp.path / "out" / "summary.json"));
    std::map<std::string, nlohmann::json> byMethod;
    for (const auto& m : j["ma_section"]) byMethod[m["method"].get<std::string>()] = m;
    const auto& smooth = byMethod["smooth"]["meridian_medial_points_by_status"];
    ASSERT_TRUE(smooth.contains("converged"));
    ASSERT_TRUE(smooth.contains("focal"));
    EXPECT_GT(smooth["converged"]["count"].get<int>(), 4000);
    EXPECT_LT(smooth["converged"]["max_distance_to_predicted_segment"].get<double>(), 0.02 * std::abs(seg.shift));
    EXPECT_GT(smooth["focal"]["max_distance_to_predicted_segment"].get<double>(), 0.2 * std::abs(seg.shift));
    double shrinkingWorst = 0;
    for (const auto& [status, b] : byMethod["shrinking-points"]["meridian_medial_points_by_status"].items())
        shrinkingWorst = std::max(shrinkingWorst, b["max_distance_to_predicted_segment"].get<double>());
    EXPECT_LT(shrinkingWorst, 0.02 * std::abs(seg.shift));

    const auto ma = lines(slurp(tmp.path / "out" / "torus_ma_section.csv"));
    ASSERT_EQ(ma[0], "method,x,z,distance_to_circle,distance_to_predicted");
    std::map<std::string, double> toSegment, toCircle;
    std::map<std::string, int> count;
    for (std::size_t i = 1; i < ma.size(); ++i) {
        const auto f = fields(ma[i]);
        ASSERT_EQ(f.size(), 5u);
        const double x = std::stod(f[1]), z = std::stod(f[2]);
        EXPECT_NEAR(std::stod(f[3]), std::hypot(x - 3, z), 1e-9);
        EXPECT_NEAR(std::stod(f[4]), distanceToSegment(seg, 3, x, z), 1e-9);
        toSegment[f[0]] = std::max(toSegment[f[0]], std::stod(f[4]));
        toCircle[f[0]] = std::max(toCircle[f[0]], std::stod(f[3]));
        ++count[f[0]];
    }
    for (const char* m : {"smooth", "poles", "shrinking-points", "sampling2d"}) EXPECT_GT(count[m], 10) << m;
    EXPECT_LT(toSegment["smooth"], 0.75 * std::abs(seg.shift));
    EXPECT_LT(toSegment["shrinking-points"], 0.02 * std::abs(seg.shift));
    EXPECT_GT(toCircle["smooth"], 0.5 * std::abs(seg.shift));  // the section is not the analytic circle's point
    EXPECT_LT(toCircle["smooth"], 2 * std::abs(seg.shift));
    EXPECT_TRUE(j["surface_section"]["all_inside"].get<bool>());

    const CliResult bad = runCli("study torus --R 1 --r 2 -o " + shellQuote(tmp.str("bad")));
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_EQ(lines(bad.err).size(), 1u) << bad.err;
    EXPECT_FALSE(fs::exists(tmp.path / "bad"));
}
