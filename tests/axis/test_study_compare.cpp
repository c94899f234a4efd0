// Soup Chamfer distance (medial/SoupDistance.h) and `medialoop study compare`: a soup against
// itself is at distance ~0, against a translated copy at most the translation; the command's
// CSV has one row per method and level and the smooth method converges toward its reference.
#include "AxisTestUtil.h"
#include "support/Cli.h"

#include "medialoop/base/Errors.h"
#include "medialoop/medial/SoupDistance.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>

using namespace medialoop;
using namespace axistest;
using namespace mltest;

TEST(SoupDistance, ZeroAgainstItselfAndAtMostATranslation) {
    const AxisRun run = runAxis(loadControlMesh(asset("hand480.off")).mesh, 3);
    const double D = run.surface->diameter();
    const ChamferDistance self = chamferDistance(run.axis.inner, run.axis.inner, 20000);
    EXPECT_LT(self.rmsAToB, 1e-6 * D);
    EXPECT_LT(self.rmsBToA, 1e-6 * D);
    MedialSoup moved = run.axis.inner;
    const Vec3 shift(0.003 * D, -0.002 * D, 0.001 * D);
    for (Vec3& p : moved.points) p += shift;
    const ChamferDistance c = chamferDistance(run.axis.inner, moved, 20000);
    EXPECT_LE(c.rmsAToB, shift.norm() * (1 + 1e-9));
    EXPECT_LE(c.rmsBToA, shift.norm() * (1 + 1e-9));
    EXPECT_GT(c.rmsAToB, 0.2 * shift.norm());
    // Same seed, same samples: the same number.
    EXPECT_EQ(chamferDistance(run.axis.inner, moved, 20000).rmsAToB, c.rmsAToB);
    MedialSoup empty;
    EXPECT_THROW(chamferDistance(empty, moved, 100), InputError);
}

namespace {
// A grid of N x N squares (two triangles each) over [X0, X1]^2 at height Z, with a bump of
// HEIGHT at every other vertex (0: flat).
MedialSoup gridSoup(int n, double x0, double x1, double z, double bump) {
    MedialSoup s;
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
            const double x = x0 + (x1 - x0) * i / n, y = x0 + (x1 - x0) * j / n;
            s.points.emplace_back(x, y, z + ((i + j) % 2 ? bump : 0.0));
            s.radii.push_back(0);
        }
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const int a = i * (n + 1) + j, b = a + 1, c = a + n + 1, d = c + 1;
            s.triangles.push_back({a, c, b});
            s.triangles.push_back({b, c, d});
        }
    return s;
}
}  // namespace

// Every sample of a flat soup above a larger flat soup is at the height exactly: a query that
// returned any but the closest triangle (a stale hint) would come out larger.
TEST(SoupDistance, ParallelGridsAreAtTheirHeightAndAPreparedReferenceAgrees) {
    const MedialSoup below = gridSoup(60, -1, 1, 0, 0), above = gridSoup(17, -0.5, 0.5, 0.01, 0);
    const ChamferDistance c = chamferDistance(above, below, 50000);
    EXPECT_NEAR(c.rmsAToB, 0.01, 1e-12);
    EXPECT_GT(c.rmsBToA, 0.01);  // most of the larger grid is beside the smaller one
    const ChamferReference prepared(below, 50000, 2);
    const ChamferDistance p = prepared.distanceTo(above, 1);
    EXPECT_EQ(p.rmsAToB, c.rmsAToB);
    EXPECT_EQ(p.rmsBToA, c.rmsBToA);
    // A bumpy reference: the nearest triangle changes from sample to sample.
    const MedialSoup bumpy = gridSoup(40, -1, 1, 0, 0.02);
    const ChamferReference b(bumpy, 50000, 2);
    const ChamferDistance q = b.distanceTo(above, 1);
    EXPECT_EQ(q.rmsAToB, chamferDistance(above, bumpy, 50000).rmsAToB);
    EXPECT_GT(q.rmsAToB, 0.0);
    EXPECT_LT(q.rmsAToB, 0.01);
}

TEST(StudyCompareCli, OneRowPerMethodAndLevelAndTheSmoothMethodConverges) {
    TempDir tmp;
    const CliResult r = runCli("-q study compare " + shellQuote(asset("hand480.off")) +
                               " --levels 1,2,4 --reference-level 6 --points 20000 --no-plots" + tmp.cache() + " -o " +
                               shellQuote(tmp.str("out")));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto rows = lines(slurp(tmp.path / "out" / "compare.csv"));
    ASSERT_EQ(rows.size(), 1u + 4 * 3);  // smooth, poles, shrinking-points, power-shape
    EXPECT_EQ(rows[0], "method,level,foot_points,chamfer_rms_to_reference,chamfer_rms_from_reference,seconds,peak_memory_mib");
    std::vector<double> smooth;
    for (std::size_t i = 1; i < rows.size(); ++i)
        if (rows[i].rfind("smooth,", 0) == 0) smooth.push_back(numbers(rows[i].substr(7), ',')[2]);
    ASSERT_EQ(smooth.size(), 3u);
    EXPECT_EQ(std::count_if(rows.begin(), rows.end(), [](const std::string& l) { return l.rfind("power-shape,", 0) == 0; }), 3);
    EXPECT_GT(smooth[0], smooth[1]);
    EXPECT_GT(smooth[1], smooth[2]);
    const auto j = nlohmann::json::parse(slurp(tmp.path / "out" / "summary.json"));
    EXPECT_EQ(j["reference_level"], 6);
    EXPECT_EQ(j["rows"].size(), 12u);

    const CliResult bad = runCli("study compare " + shellQuote(asset("hand480.off")) + " --levels 2,x -o " +
                                 shellQuote(tmp.str("bad")));
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_EQ(lines(bad.err).size(), 1u) << bad.err;
    EXPECT_FALSE(fs::exists(tmp.path / "bad"));
}
