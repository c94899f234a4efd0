// `medialoop evaluate` end to end: a uniform tessellation of the default mesh's limit surface
// as the candidate (its vertices lie on the surface, its flat triangles off it by the chord
// error), and bad candidates refused with one line before anything is computed or written.
#include "support/Cli.h"
#include "support/TestFiles.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

using namespace mltest;

TEST(EvaluateCli, ReportsBothDirectionsTheVertexEpsAndAHistogram) {
    TempDir tmp;
    const std::string mesh = shellQuote(asset("hand480.off"));
    ASSERT_EQ(runQuiet("tessellate " + mesh + " --level 3 -o " + shellQuote(tmp.str("t3.obj"))), 0);
    ASSERT_EQ(runQuiet("tessellate " + mesh + " --level 6 -o " + shellQuote(tmp.str("t6.obj"))), 0);
    auto run = [&](const std::string& cand, const std::string& out) {
        const CliResult r = runCli("-q evaluate " + mesh + " --level 3 --samples 20000 --surface-level 8" + tmp.cache() +
                                   " --candidate " + shellQuote(tmp.str(cand)) + " -o " + shellQuote(tmp.str(out)));
        EXPECT_EQ(r.exitCode, 0) << r.err;
        return nlohmann::json::parse(slurp(tmp.path / out / "summary.json"));
    };
    const auto coarse = run("t3.obj", "e3"), fine = run("t6.obj", "e6");
    for (const auto* j : {&coarse, &fine}) {
        EXPECT_EQ((*j)["candidate_to_surface"]["samples"], 20000);
        EXPECT_GT((*j)["candidate_to_surface"]["hausdorff_over_D"].get<double>(), 0);
        EXPECT_GE((*j)["candidate_to_surface"]["hausdorff_over_D"].get<double>(),
                  (*j)["candidate_to_surface"]["rms_over_D"].get<double>());
        EXPECT_GE((*j)["candidate_to_surface"]["rms_over_D"].get<double>(),
                  (*j)["candidate_to_surface"]["mean_over_D"].get<double>());
    }
    // Chord error ~ h^2: doubling the level (3 -> 6) divides the distances by ~4 (at least 3).
    EXPECT_GT(coarse["candidate_to_surface"]["hausdorff_over_D"].get<double>(),
              3 * fine["candidate_to_surface"]["hausdorff_over_D"].get<double>());
    EXPECT_GT(coarse["surface_to_candidate"]["rms_over_D"].get<double>(),
              3 * fine["surface_to_candidate"]["rms_over_D"].get<double>());
    EXPECT_GT(coarse["vertex_eps"].get<double>(), fine["vertex_eps"].get<double>());
    EXPECT_TRUE(fs::exists(tmp.path / "e6" / "distances.csv"));
    if (fine["histogram_png"].get<bool>()) {
        EXPECT_GT(fs::file_size(tmp.path / "e6" / "distances.png"), 1000u);
    }
}

TEST(EvaluateCli, NonTriangleOrMissingCandidateIsAOneLineErrorAndWritesNothing) {
    TempDir tmp;
    const std::string mesh = shellQuote(asset("hand480.off"));
    // Issue 22: one triangle at +-1e300 (its area overflows; it crashed in CGAL's area sampler).
    writeText(tmp.path / "huge.obj", "v 1e300 0 0\nv 0 1e300 0\nv -1e300 -1e300 1e300\nf 1 2 3\n");
    for (const std::string& cand : {testData("bad/quad_faces.off"), testData("bad/garbage.off"), tmp.str("missing.obj"),
                                    tmp.str("huge.obj")}) {
        SCOPED_TRACE(cand);
        const CliResult r = runCli("evaluate " + mesh + " --level 2" + tmp.cache() + " --candidate " + shellQuote(cand) +
                                   " -o " + shellQuote(tmp.str("out")));
        EXPECT_EQ(r.exitCode, 2);
        const auto errLines = lines(r.err);
        ASSERT_EQ(errLines.size(), 1u) << r.err;
        EXPECT_EQ(errLines[0].rfind("medialoop: error: ", 0), 0u) << errLines[0];
        EXPECT_FALSE(fs::exists(tmp.path / "out"));
    }
}

// Issue 22: evaluate said eps = 2.30 for a remesh certified at eps = 1: its worst point was
// inside a delta-disk around a singular EV, which remesh (like sample) leaves out and evaluate
// did not. Now its eps is over the same surface as the certificate's, and the disks apart.
TEST(EvaluateCli, TheVertexEpsOfACertifiedRemeshLeavesOutTheDeltaDisksAsItsCertificate) {
    TempDir tmp;
    const std::string mesh = shellQuote(asset("bunny440.off"));  // 6 valence-3 EVs: singular
    ASSERT_EQ(runQuiet("remesh " + mesh + " -l 3 --eps 1 --analysis-level 8" + tmp.cache() + " -o " + shellQuote(tmp.str("r"))), 0);
    const auto remesh = nlohmann::json::parse(slurp(tmp.path / "r" / "summary.json"));
    ASSERT_TRUE(remesh["certificate"]["certified"].get<bool>());
    const CliResult r = runCli("-q evaluate " + mesh + " -l 3 --samples 2000 --surface-level 24 --no-plots" + tmp.cache() +
                               " --candidate " + shellQuote(tmp.str("r/remesh.obj")) + " -o " + shellQuote(tmp.str("e")));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(slurp(tmp.path / "e" / "summary.json"));
    EXPECT_LE(j["vertex_eps"].get<double>(), 1.0) << "the certified remesh is no eps = 1 sample outside delta";
    EXPECT_GT(j["surface_points_within_delta"].get<long>(), 0);
    EXPECT_GT(j["delta"].get<double>(), 0);
}
