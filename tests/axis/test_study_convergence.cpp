// `medialoop study convergence` (seed ch. 5.1): the lfs RMSE against the finest level falls
// with the level (Fig. 5.4); the smooth method's medial point at a lifted control vertex is
// the maximal ball at a foot point that is the same at every level, so it moves by no more
// than the search tolerance times the radius sensitivity (Eq. 5.2) between levels, while the
// Voronoi poles, built from the samples, converge as the samples densify; bad level lists
// are refused before anything is written.
#include "AxisTestUtil.h"
#include "support/Cli.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

using namespace medialoop;
using namespace axistest;
using namespace mltest;

namespace {
std::vector<std::vector<double>> csvRows(const fs::path& file, std::string* header = nullptr) {
    const auto rows = lines(slurp(file));
    if (header && !rows.empty()) *header = rows[0];
    std::vector<std::vector<double>> out;
    for (std::size_t i = 1; i < rows.size(); ++i) out.push_back(numbers(rows[i], ','));
    return out;
}
}  // namespace

TEST(StudyConvergenceCli, LfsRmseFallsWithTheLevelAndControlVertexMedialPointsStay) {
    TempDir tmp;
    const CliResult r = runCli("-q study convergence " + shellQuote(asset("eight400.off")) +
                               " --levels 1,2,3,5 --start-level 8 --no-plots" + tmp.cache() + " -o " +
                               shellQuote(tmp.str("out")));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::string header;
    const auto rows = csvRows(tmp.path / "out" / "convergence.csv", &header);
    EXPECT_EQ(header, "level,foot_points,lfs_rmse,lfs_max_error,medial_rms_inner,medial_rms_outer,medial_rms,medial_max,"
                      "medial_pairs,singular_pairs,medial_rms_nonsingular,seconds,from_cache");
    ASSERT_EQ(rows.size(), 4u);
    // lfs RMSE (column 2) strictly decreasing toward the finest level, where it is 0.
    EXPECT_GT(rows[0][2], rows[1][2]);
    EXPECT_GT(rows[1][2], rows[2][2]);
    EXPECT_GT(rows[2][2], 0.0);
    EXPECT_EQ(rows[3][2], 0.0);
    EXPECT_EQ(rows[3][6], 0.0);
    // The coarse lfs is an overestimate region by region, but its RMSE is within 0.1 D.
    EXPECT_LT(rows[0][2], 0.1);
    for (const auto& row : rows) EXPECT_GT(row[11], 0.0);  // a time per level

    // Per control vertex: the smooth medial point moves by at most 30 tau (1 + |grad R|)
    // (tau = 1e-6 D) from its finest-level position, tau being the closest-point tolerance
    // that the neighbour start may use differently at each level.
    const auto vrows = lines(slurp(tmp.path / "out" / "convergence_vertices.csv"));
    ASSERT_EQ(vrows[0], "level,vertex,side,status,deviation,radius_gradient");
    std::size_t checked = 0, outside = 0;
    for (std::size_t i = 1; i < vrows.size(); ++i) {
        const auto f = fields(vrows[i]);
        ASSERT_EQ(f.size(), 6u);
        const double dev = std::stod(f[4]), gain = std::stod(f[5]);
        ++checked;
        outside += dev > 30e-6 * (1 + gain);
    }
    const auto j = nlohmann::json::parse(slurp(tmp.path / "out" / "summary.json"));
    const int V = j["control_vertices"];
    EXPECT_EQ(V, 197);
    EXPECT_GT(checked, std::size_t(3 * V));  // three coarse levels, inner and bounded outer spheres
    EXPECT_LE(outside, checked / 100) << outside << " of " << checked;
    EXPECT_EQ(j["finest_level"], 5);
}

TEST(StudyConvergenceCli, VoronoiPolesConvergeAsTheSamplesDensify) {
    TempDir tmp;
    const CliResult r = runCli("-q study convergence " + shellQuote(asset("eight400.off")) +
                               " --method poles --levels 1,2,3,5 --start-level 8 --no-plots" + tmp.cache() + " -o " +
                               shellQuote(tmp.str("out")));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto rows = csvRows(tmp.path / "out" / "convergence.csv");
    ASSERT_EQ(rows.size(), 4u);
    // The inner poles at the control vertices approach their level-8 positions.
    EXPECT_GT(rows[0][4], rows[1][4]);
    EXPECT_GT(rows[1][4], rows[2][4]);
    EXPECT_GT(rows[2][4], 0.0);
    EXPECT_GT(rows[0][2], rows[2][2]);  // and lfs with them
}

TEST(StudyConvergenceCli, BadLevelListsAreRefusedAndNothingIsWritten) {
    TempDir tmp;
    for (const char* levels : {"\"\"", "4,2", "2,2", "4", "0,2", "2,x", "2,200"}) {
        const CliResult bad = runCli("study convergence " + shellQuote(asset("hand480.off")) + " --levels " + levels +
                                     " -o " + shellQuote(tmp.str("bad")));
        EXPECT_EQ(bad.exitCode, 2) << levels;
        EXPECT_EQ(lines(bad.err).size(), 1u) << levels << ": " << bad.err;
        EXPECT_NE(bad.err.find("--levels"), std::string::npos) << bad.err;
        EXPECT_FALSE(fs::exists(tmp.path / "bad")) << levels;
    }
}
