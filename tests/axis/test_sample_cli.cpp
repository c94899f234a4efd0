// `medialoop sample` and `medialoop analyze` end to end: the files and their formats, the
// triangle budget (met from below, or a one-line error when eps = 1 already exceeds it), the
// independent analysis with its lfs convergence entry, and rejected parameters.
#include "support/Cli.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <chrono>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace mltest;

namespace {

const std::string kEight = std::string(MEDIALOOP_ASSETS_DIR) + "/eight400.off";
const std::string kHand = std::string(MEDIALOOP_ASSETS_DIR) + "/hand480.off";

nlohmann::json readJson(const fs::path& p) { return nlohmann::json::parse(slurp(p)); }

}  // namespace

TEST(SampleCli, WritesColouredMeshPointsDepthsAndSummary) {
    TempDir t;
    ASSERT_EQ(runQuiet("sample " + kEight + " -l 3 --eps 0.5" + t.cache() + " -o " + t.str("o")), 0);
    for (const char* f : {"eps_mesh.obj", "eps_points.csv", "eps_depth.csv", "summary.json"})
        ASSERT_TRUE(fs::exists(t.path / "o" / f)) << f;
    const nlohmann::json j = readJson(t.path / "o" / "summary.json");
    const long samples = j.at("sampling").at("samples"), triangles = j.at("sampling").at("triangles");
    const int maxDepth = j.at("sampling").at("max_depth");
    EXPECT_EQ(j.at("sampling").at("eps").get<double>(), 0.5);
    EXPECT_EQ(j.at("parameters").at("level").get<int>(), 3);
    EXPECT_GT(samples, 400);

    // OBJ: 'v x y z r g b' per sample, colours in [0, 1]; 'f' triangles forming a closed,
    // consistently oriented surface (each directed edge once, its reverse once).
    std::vector<std::vector<double>> verts;
    std::map<std::pair<long, long>, int> directed;
    long faces = 0;
    for (const std::string& l : lines(slurp(t.path / "o" / "eps_mesh.obj"))) {
        if (l.rfind("v ", 0) == 0) {
            const std::vector<double> x = numbers(l.substr(2), ' ');
            ASSERT_EQ(x.size(), 6u) << l;  // x y z r g b
            for (int c = 3; c < 6; ++c) EXPECT_TRUE(x[c] >= 0 && x[c] <= 1) << l;
            verts.push_back(x);
        } else if (l.rfind("f ", 0) == 0) {
            const std::vector<double> f = numbers(l.substr(2), ' ');
            ASSERT_EQ(f.size(), 3u) << l;
            ++faces;
            for (int i = 0; i < 3; ++i) ++directed[{long(f[i]), long(f[(i + 1) % 3])}];
        }
    }
    EXPECT_EQ(long(verts.size()), samples);
    EXPECT_EQ(faces, triangles);
    long badEdges = 0;
    for (const auto& [e, n] : directed) {
        auto rev = directed.find({e.second, e.first});
        badEdges += n != 1 || rev == directed.end() || rev->second != 1 || e.first < 1 || e.first > samples;
    }
    EXPECT_EQ(badEdges, 0);
    // Not all one colour: the depth varies on this mesh.
    bool colourVaries = false;
    for (const auto& v : verts) colourVaries |= v[3] != verts[0][3] || v[4] != verts[0][4] || v[5] != verts[0][5];
    EXPECT_TRUE(colourVaries);

    // Points: the documented header, one row per OBJ vertex at the same position.
    const std::vector<std::string> pts = lines(slurp(t.path / "o" / "eps_points.csv"));
    ASSERT_FALSE(pts.empty());
    EXPECT_EQ(pts[0], "patch,u,v,x,y,z,depth,lfs");
    ASSERT_EQ(long(pts.size()) - 1, samples);
    const std::vector<std::string> depth = lines(slurp(t.path / "o" / "eps_depth.csv"));
    ASSERT_FALSE(depth.empty());
    EXPECT_EQ(depth[0], "vertex,depth");
    ASSERT_EQ(long(depth.size()) - 1, samples);
    long bad = 0;
    for (long i = 0; i < samples; ++i) {
        const std::vector<double> r = numbers(pts[i + 1], ',');
        const std::vector<double> d = numbers(depth[i + 1], ',');
        if (r.size() != 8 || d.size() != 2) {
            ++bad;
            continue;
        }
        const bool ok = r[0] >= 0 && r[0] < 398 && r[1] >= 0 && r[2] >= 0 && r[1] + r[2] <= 1 &&
                        std::abs(r[3] - verts[i][0]) < 1e-9 && std::abs(r[4] - verts[i][1]) < 1e-9 &&
                        std::abs(r[5] - verts[i][2]) < 1e-9 && r[6] >= 0 && r[6] <= maxDepth && r[7] > 0 &&
                        d[0] == double(i) && d[1] == r[6];
        bad += !ok;
    }
    EXPECT_EQ(bad, 0);
}

TEST(SampleCli, TriangleBudgetIsMetFromBelow) {
    TempDir t;
    // The cuboid needs 1648 triangles at eps = 1 (at l = 3), so 3500 is reachable.
    ASSERT_EQ(runQuiet("generate cuboid -o " + t.str("cuboid.off")), 0);
    ASSERT_EQ(runQuiet("sample " + t.str("cuboid.off") + " -l 3 --triangles 3500" + t.cache() + " -o " + t.str("o")), 0);
    const nlohmann::json j = readJson(t.path / "o" / "summary.json");
    const long n = j.at("sampling").at("triangles");
    const double eps = j.at("sampling").at("eps");
    std::printf("cuboid --triangles 3500: eps = %.4f, %ld triangles, %zu bisection steps\n", eps, n,
                j.at("triangle_budget").at("bisection").size());
    EXPECT_LE(n, 3500);
    EXPECT_GE(n, 3000);
    EXPECT_GT(eps, 0);
    EXPECT_LE(eps, 1);
    EXPECT_EQ(j.at("triangle_budget").at("target").get<long>(), 3500);
    // No probe of the search builds a mesh far beyond the budget.
    for (const auto& step : j.at("triangle_budget").at("bisection")) EXPECT_LT(step.at("triangles").get<long>(), 8 * 3500);
    EXPECT_TRUE(fs::exists(t.path / "o" / "uniform_mesh.obj"));
    long faces = 0;
    for (const std::string& l : lines(slurp(t.path / "o" / "eps_mesh.obj"))) faces += l.rfind("f ", 0) == 0;
    EXPECT_EQ(faces, n);
}

TEST(SampleCli, BudgetBelowEpsOneIsAOneLineError) {
    TempDir t;
    // With the seed's criterion hand480 needs ~28,000 triangles at eps = 1: 3500 cannot be met
    // with eps in (0, 1]. (The tight criterion, proven against lfs / (1 + eta), needs ~3,700
    // there, so 3800 is met: below.)
    const fs::path err = t.path / "err.txt";
    EXPECT_EQ(runQuiet("sample " + kHand + " -l 3 --criterion seed --triangles 3500" + t.cache() + " -o " + t.str("o"), err), 2);
    const std::vector<std::string> e = lines(slurp(err));
    ASSERT_EQ(e.size(), 1u) << slurp(err);
    EXPECT_EQ(e[0].rfind("medialoop: error: ", 0), 0u) << e[0];
    EXPECT_NE(e[0].find("--triangles"), std::string::npos) << e[0];
    EXPECT_NE(e[0].find("3500"), std::string::npos) << e[0];
    EXPECT_NE(e[0].find("eps = 1"), std::string::npos) << e[0];
    EXPECT_FALSE(fs::exists(t.path / "o" / "summary.json"));
    // The default (tight) criterion comes within 9 % of the seed's headline budget on the
    // default mesh, with the lfs error margin (without it: 3,478 triangles).
    ASSERT_EQ(runQuiet("sample " + kHand + " -l 3 --triangles 3800" + t.cache() + " -o " + t.str("tight")), 0);
    const nlohmann::json j = readJson(t.path / "tight" / "summary.json");
    EXPECT_EQ(j.at("parameters").at("criterion").get<std::string>(), "tight");
    EXPECT_EQ(j.at("sampling").at("criterion").get<std::string>(), "tight");
    EXPECT_LE(j.at("sampling").at("triangles").get<long>(), 3800);
}

TEST(AnalyzeCli, WritesAnalysisWithoutViolationsAndLfsRmse) {
    TempDir t;
    ASSERT_EQ(runQuiet("analyze " + kEight + " -l 3 --eps 0.5 --analysis-level 16 --reference-level 8" + t.cache() +
                  " -o " + t.str("o")),
              0);
    ASSERT_TRUE(fs::exists(t.path / "o" / "analysis.csv"));
    const nlohmann::json j = readJson(t.path / "o" / "summary.json");
    EXPECT_EQ(j.at("violations").get<long>(), 0);
    EXPECT_LT(j.at("ratio_max").get<double>(), 0.5);
    EXPECT_EQ(j.at("analysis_level").get<int>(), 16);
    ASSERT_TRUE(j.contains("lfs_rmse_vs_reference"));
    const double rmse = j.at("lfs_rmse_vs_reference").at("rmse_over_D");
    EXPECT_EQ(j.at("lfs_rmse_vs_reference").at("reference_level").get<int>(), 8);
    EXPECT_TRUE(std::isfinite(rmse) && rmse >= 0 && rmse < 0.02) << rmse;
    std::printf("analyze eight400 eps 0.5: ratio max %.4f, lfs RMSE l=3 vs l=8 %.3g D\n",
                j.at("ratio_max").get<double>(), rmse);

    // Level 16 on eight400 (V 197, E 597, F 398): V + 15 E + F 15 14 / 2 points, each with
    // ratio = d / lfs < eps.
    const std::vector<std::string> csv = lines(slurp(t.path / "o" / "analysis.csv"));
    ASSERT_FALSE(csv.empty());
    EXPECT_EQ(csv[0], "x,y,z,d,lfs,ratio");
    EXPECT_EQ(long(csv.size()) - 1, j.at("analysis_points").get<long>());
    EXPECT_EQ(long(csv.size()) - 1, 197 + 597 * 15 + 398 * 15 * 14 / 2);
    long bad = 0;
    double worst = 0;
    for (std::size_t i = 1; i < csv.size(); ++i) {
        const std::vector<double> r = numbers(csv[i], ',');
        if (r.size() != 6 || !(r[4] > 0) || !(r[3] >= 0)) {
            ++bad;
            continue;
        }
        bad += !(std::abs(r[5] - r[3] / r[4]) <= 1e-12 * (1 + r[5])) || !(r[5] < 0.5);
        worst = std::max(worst, r[5]);
    }
    EXPECT_EQ(bad, 0);
    EXPECT_NEAR(worst, j.at("ratio_max").get<double>(), 1e-12);
}

TEST(SampleCli, EpsOutsideZeroOneAndBadBudgetsAreErrors) {
    TempDir t;
    const fs::path err = t.path / "err.txt";
    for (const char* cmd : {"sample", "analyze"})
        for (const char* e : {"0", "1.5", "-1"}) {
            EXPECT_EQ(runQuiet(std::string(cmd) + " " + kEight + " -l 3 --eps " + e + t.cache() + " -o " + t.str("o"), err),
                      2)
                << cmd << " --eps " << e;
            const std::vector<std::string> msg = lines(slurp(err));
            ASSERT_EQ(msg.size(), 1u) << slurp(err);
            EXPECT_NE(msg[0].find("eps"), std::string::npos) << msg[0];
        }
    for (const char* n : {"0", "-5"})
        EXPECT_EQ(runQuiet("sample " + kEight + " -l 3 --triangles " + std::string(n) + t.cache() + " -o " + t.str("o")), 2)
            << "--triangles " << n;
    EXPECT_FALSE(fs::exists(t.path / "o" / "summary.json"));
}

// A bad output location, or two ways of choosing eps at once, fail before any computation:
// one line, exit 2, in well under a second, and nothing is written.
TEST(SampleCli, BadOutputFolderAndConflictingOptionsFailAtOnce) {
    TempDir t;
    const fs::path err = t.path / "err.txt";
    { std::ofstream(t.path / "a_file") << "x"; }
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"sample " + kHand + " -l 8 --eps 0.5 -o " + t.str("a_file"), "output folder is a file"},
        {"sample " + kHand + " -l 8 --eps 0.5 -o " + t.str("a_file") + "/sub", "not a writable directory"},
        {"axis " + kHand + " -l 8 -o /proc/medialoop-out", "not a writable directory"},
        {"sample " + kHand + " -l 8 --eps 0.5 -o ''", "output folder is empty"},
        {"sample " + kHand + " -l 8 --eps 0.5 --triangles 100 -o " + t.str("o"), "excludes"},
    };
    for (const auto& [args, what] : cases) {
        const auto t0 = std::chrono::steady_clock::now();
        EXPECT_EQ(runQuiet(args + t.cache(), err), 2) << args;
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        EXPECT_LT(s, 5.0) << args << ": computed before failing";  // the l = 8 axis alone takes ~7 s
        const std::vector<std::string> msg = lines(slurp(err));
        ASSERT_EQ(msg.size(), 1u) << slurp(err);
        EXPECT_NE(msg[0].find(what), std::string::npos) << msg[0];
    }
    EXPECT_FALSE(fs::exists(t.path / "o"));
    EXPECT_FALSE(fs::exists(t.path / "cache"));
}

// Sizes that would run for hours are refused before the sampling, with the estimate in one
// line; --triangles above the limit before any computation. Nothing is written, and the
// refusal comes within seconds (the medial axis at l = 2, then the estimate).
TEST(SampleCli, HugeSamplingsAreRefusedWithAnEstimateUnlessForced) {
    TempDir t;
    const fs::path err = t.path / "err.txt";
    const std::regex refusal(
        R"(medialoop: error: (--eps|--triangles|--analysis-level) (\S+) would need ~(\S+) (triangles|analysis points) )"
        R"(\(limit 2e\+06\); use --force to run anyway)");
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"sample", "--eps 1e-6"},
        {"sample", "--eps 1e-300"},
        {"sample", "--triangles 3000000000"},
        {"analyze", "--eps 1e-6"},
        {"analyze", "--eps 0.5 --analysis-level 512"}};
    for (const auto& [cmd, args] : cases) {
        const auto t0 = std::chrono::steady_clock::now();
        EXPECT_EQ(runQuiet(cmd + " " + kEight + " -l 2 " + args + t.cache() + " -o " + t.str("o"), err), 2) << args;
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        EXPECT_LT(s, 20.0) << args;
        const std::vector<std::string> msg = lines(slurp(err));
        ASSERT_EQ(msg.size(), 1u) << slurp(err);
        std::smatch m;
        ASSERT_TRUE(std::regex_match(msg[0], m, refusal)) << msg[0];
        EXPECT_NE(args.find(m[1].str() + " "), std::string::npos) << msg[0];
        EXPECT_GT(std::stod(m[3].str()), 2e6) << msg[0];
        EXPECT_FALSE(fs::exists(t.path / "o")) << args;
    }
    // --force skips the refusal: the run starts (and is stopped here by a 3 s timeout).
    const std::string forced = "timeout --preserve-status -s TERM 3 " + shellQuote(MEDIALOOP_CLI) + " -q sample " + kEight +
                               " -l 2 --eps 1e-6 --force" + t.cache() + " -o " + t.str("o") + " 2> " + err.string();
    const int rc = std::system(forced.c_str());
    EXPECT_EQ(WEXITSTATUS(rc), 130) << slurp(err);
    EXPECT_NE(slurp(err).find("interrupted"), std::string::npos) << slurp(err);

    // Below the limit the estimate is in the summary, near the sampling's count.
    ASSERT_EQ(runQuiet("sample " + kEight + " -l 2 --eps 0.5" + t.cache() + " -o " + t.str("ok")), 0);
    const nlohmann::json j = readJson(t.path / "ok" / "summary.json");
    const double estimate = j.at("sampling").at("estimated_triangles"), n = j.at("sampling").at("triangles");
    EXPECT_GT(estimate, 0.5 * n);
    EXPECT_LT(estimate, 2 * n);
}
