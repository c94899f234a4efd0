// `medialoop axis` end to end: outputs, the on-disk cache (reuse, corruption, misses) and
// identical files with one or two threads.
#include "support/Cli.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using namespace mltest;

namespace {

const std::string kMesh = std::string(MEDIALOOP_ASSETS_DIR) + "/eight400.off";

bool fromCache(const fs::path& summary) { return slurp(summary).find("\"from_cache\": true") != std::string::npos; }

}  // namespace

TEST(AxisCli, WritesAllOutputsWithTheDocumentedHeader) {
    TempDir t;
    ASSERT_EQ(runQuiet("axis " + kMesh + " -l 2 --cache-dir " + (t.path / "c").string() + " -o " + (t.path / "o").string() +
                  " --spheres 5"),
              0);
    for (const char* f : {"spheres_inner.csv", "spheres_outer.csv", "ma_inner.obj", "ma_outer.obj", "ma_inner.ma",
                          "ma_outer.ma", "summary.json", "spheres_inner_mesh.obj"})
        EXPECT_TRUE(fs::exists(t.path / "o" / f)) << f;
    const std::string csv = slurp(t.path / "o" / "spheres_inner.csv");
    EXPECT_EQ(csv.substr(0, csv.find('\n')), "patch,u,v,fx,fy,fz,nx,ny,nz,cx,cy,cz,r,tpatch,tu,tv,tx,ty,tz,status");
    // .ma: "nv ne nf" then that many v, e and f lines.
    std::istringstream ma(slurp(t.path / "o" / "ma_inner.ma"));
    long nv, ne, nf;
    ma >> nv >> ne >> nf;
    long v = 0, e = 0, f = 0;
    for (std::string tag; ma >> tag;) {
        std::string rest;
        std::getline(ma, rest);
        v += tag == "v";
        e += tag == "e";
        f += tag == "f";
    }
    EXPECT_EQ(v, nv);
    EXPECT_EQ(e, ne);
    EXPECT_EQ(f, nf);
    EXPECT_GT(nf, 0);
}

TEST(AxisCli, CacheIsReusedCheckedAndKeyedByParameters) {
    TempDir t;
    const std::string cache = " --cache-dir " + (t.path / "c").string();
    ASSERT_EQ(runQuiet("axis " + kMesh + " -l 2" + cache + " -o " + (t.path / "a").string()), 0);
    EXPECT_FALSE(fromCache(t.path / "a" / "summary.json"));
    ASSERT_EQ(runQuiet("axis " + kMesh + " -l 2" + cache + " -o " + (t.path / "b").string()), 0);
    EXPECT_TRUE(fromCache(t.path / "b" / "summary.json"));
    EXPECT_EQ(slurp(t.path / "a" / "spheres_outer.csv"), slurp(t.path / "b" / "spheres_outer.csv"));

    // Truncate the entry: detected, recomputed, and the result is the same.
    // Two entries: the spheres' (axis-*) and the lfs refinement's (refine-*).
    ASSERT_EQ(std::distance(fs::directory_iterator(t.path / "c"), fs::directory_iterator()), 2);
    fs::path entry;
    for (const auto& e : fs::directory_iterator(t.path / "c"))
        if (e.path().filename().string().rfind("axis-", 0) == 0) entry = e.path();
    ASSERT_FALSE(entry.empty());
    fs::resize_file(entry, fs::file_size(entry) / 2);
    ASSERT_EQ(runQuiet("axis " + kMesh + " -l 2" + cache + " -o " + (t.path / "c2").string()), 0);
    EXPECT_FALSE(fromCache(t.path / "c2" / "summary.json"));
    EXPECT_EQ(slurp(t.path / "a" / "spheres_inner.csv"), slurp(t.path / "c2" / "spheres_inner.csv"));

    // Flip one byte in the middle: the checksum catches it.
    {
        std::fstream f(entry, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(std::streamoff(fs::file_size(entry) / 2));
        char c = 0;
        f.read(&c, 1);
        f.seekp(std::streamoff(fs::file_size(entry) / 2));
        c = char(c ^ 0x5a);
        f.write(&c, 1);
    }
    ASSERT_EQ(runQuiet("axis " + kMesh + " -l 2" + cache + " -o " + (t.path / "d").string()), 0);
    EXPECT_FALSE(fromCache(t.path / "d" / "summary.json"));

    // Any parameter that changes the result misses.
    for (const char* p : {"-l 3", "-l 2 --start-level 8", "-l 2 -m 5", "-l 2 --approx-level 4", "-l 2 --search bisection"}) {
        ASSERT_EQ(runQuiet("axis " + kMesh + " " + p + cache + " -o " + (t.path / "e").string()), 0);
        EXPECT_FALSE(fromCache(t.path / "e" / "summary.json")) << p;
    }
    // Another lfs error target: the same spheres, from the cache, and a refinement of its own.
    ASSERT_EQ(runQuiet("axis " + kMesh + " -l 2 --lfs-error-target 0.05" + cache + " -o " + (t.path / "f").string()), 0);
    EXPECT_TRUE(fromCache(t.path / "f" / "summary.json"));
    EXPECT_NE(slurp(t.path / "f" / "summary.json").find("\"lfs refinement\""), std::string::npos);
    EXPECT_EQ(nlohmann::json::parse(slurp(t.path / "f" / "summary.json"))["lfs_error"]["target"], 0.05);
}

TEST(AxisCli, OneAndTwoThreadsWriteIdenticalFiles) {
    TempDir t;
    ASSERT_EQ(runQuiet("-j 1 axis " + kMesh + " -l 3 --no-cache -o " + (t.path / "one").string()), 0);
    ASSERT_EQ(runQuiet("-j 2 axis " + kMesh + " -l 3 --no-cache -o " + (t.path / "two").string()), 0);
    for (const char* f : {"spheres_inner.csv", "spheres_outer.csv", "ma_inner.obj", "ma_outer.obj"})
        EXPECT_EQ(slurp(t.path / "one" / f), slurp(t.path / "two" / f)) << f;
}

// --check-emptiness L: every bounded sphere against a level-L tessellation, in summary.json.
TEST(AxisCli, EmptinessCheckCountsEveryBoundedSphere) {
    TempDir t;
    ASSERT_EQ(runQuiet("axis " + kMesh + " -l 2 --no-cache --check-emptiness 10 -o " + (t.path / "o").string()), 0);
    const nlohmann::json j = nlohmann::json::parse(slurp(t.path / "o" / "summary.json"));
    const nlohmann::json& e = j.at("emptiness_check");
    long bounded = 0;
    for (const char* side : {"inner", "outer"})
        for (const auto& [status, n] : j["medial_axis"][side]["status"].items())
            if (status != "unbounded") bounded += n.get<long>();
    EXPECT_EQ(e.at("spheres_checked").get<long>(), bounded);
    EXPECT_EQ(e.at("dense_level").get<int>(), 10);
    EXPECT_EQ(e.at("spheres_penetrating").get<long>(), 0);
    EXPECT_LT(e.at("worst_penetration_D").get<double>(), e.at("tolerance_D").get<double>());
    EXPECT_EQ(runQuiet("axis " + kMesh + " -l 2 --check-emptiness 0 -o " + (t.path / "x").string()), 2);
    EXPECT_FALSE(fs::exists(t.path / "x"));
}

TEST(AxisCli, ImpossibleParametersAreErrors) {
    TempDir t;
    for (const char* p : {"-l 0", "-l -3", "--start-level 0", "-m 0", "-m 40", "--approx-level 11"})
        EXPECT_EQ(runQuiet("axis " + kMesh + " " + p + " -o " + (t.path / "x").string()), 2) << p;
    EXPECT_FALSE(fs::exists(t.path / "x" / "summary.json"));
    EXPECT_EQ(runQuiet("axis /nonexistent.off -o " + (t.path / "x").string()), 2);
}

// Issue 22: `axis --level 128` started on 3.3 M foot points (most of an hour, GiBs) with no
// word; now it is refused at once with the estimate, as --eps is, unless --force.
TEST(AxisCli, AFootLevelAboveTheSizeLimitIsRefusedWithItsEstimate) {
    TempDir t;
    const CliResult r = runCli("axis " + kMesh + " --level 128" + t.cache() + " -o " + shellQuote(t.str("x")));
    EXPECT_EQ(r.exitCode, 2);
    const auto e = lines(r.err);
    ASSERT_EQ(e.size(), 1u) << r.err;
    EXPECT_NE(e[0].find("--level 128 would need ~"), std::string::npos) << e[0];
    EXPECT_NE(e[0].find("foot points"), std::string::npos) << e[0];
    EXPECT_NE(e[0].find("--force"), std::string::npos) << e[0];
    EXPECT_FALSE(fs::exists(t.path / "x"));
}

// Issue 22: these knobs ran out of memory ("internal error: std::bad_alloc") or for hours;
// each is now refused at once with its estimate, through the same guard as --level and --eps.
TEST(AxisCli, EveryUniformLevelKnobIsRefusedWithItsEstimate) {
    TempDir t;
    const std::string out = " -o " + shellQuote(t.str("x"));
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"tessellate " + kMesh + " --level 512" + out + ".obj", "--level 512 would need ~5.2e+07 vertices"},
        {"axis " + kMesh + " -l 2 --check-emptiness 512" + t.cache() + out, "--check-emptiness 512 would need ~5.2e+07 samples"},
        {"evaluate " + kMesh + " --candidate " + kMesh + " -l 2 --surface-level 512 --no-plots" + t.cache() + out,
         "--surface-level 512 would need ~5.2e+07 surface points"},
        {"generate torus --nu 100000 --nv 100000" + out + ".off", "torus of 100000 x 100000 = 10000000000 vertices: at most 1e7"},
        // A study's largest level, before its first level runs (1..128 ran for an hour first).
        {"study convergence " + kMesh + " --levels 1..128" + t.cache() + out, "--levels 128 would need ~3.3e+06 foot points"},
        {"study compare " + kMesh + " --levels 2,128" + t.cache() + out, "--levels 128 would need ~3.3e+06 foot points"},
    };
    for (const auto& [command, message] : cases) {
        const CliResult r = runCli("-q " + command);  // no progress lines on a slow machine
        EXPECT_EQ(r.exitCode, 2) << command;
        const auto e = lines(r.err);
        ASSERT_EQ(e.size(), 1u) << command << "\n" << r.err;
        EXPECT_NE(e[0].find(message), std::string::npos) << e[0];
        EXPECT_FALSE(fs::exists(t.path / "x") || fs::exists(t.path / "x.obj") || fs::exists(t.path / "x.off")) << command;
    }
}

// Issue 22: four commands into one folder left one summary.json, the last one's. Each summary
// now names its command, and another command's is kept beside the new one.
TEST(AxisCli, CommandsSharingAFolderKeepEachOnesSummary) {
    TempDir t;
    const std::string out = " -o " + shellQuote(t.str("shared"));
    ASSERT_EQ(runQuiet("axis " + kMesh + " -l 2" + t.cache() + out), 0);
    ASSERT_EQ(runQuiet("sample " + kMesh + " -l 2 --eps 1" + t.cache() + out), 0);
    ASSERT_EQ(runQuiet("rates " + kMesh + " -l 2 --eps 1 --analysis-level 0" + t.cache() + out), 0);
    ASSERT_EQ(runQuiet("rates " + kMesh + " -l 2 --eps 1 --analysis-level 0" + t.cache() + out), 0);  // again: replaces its own
    const fs::path d = t.path / "shared";
    auto command = [&](const char* file) { return nlohmann::json::parse(slurp(d / file)).at("command").get<std::string>(); };
    EXPECT_EQ(command("summary.json"), "rates");
    EXPECT_EQ(command("summary.axis.json"), "axis");
    EXPECT_EQ(command("summary.sample.json"), "sample");
    long summaries = 0;
    for (const auto& e : fs::directory_iterator(d)) summaries += e.path().filename().string().rfind("summary", 0) == 0;
    EXPECT_EQ(summaries, 3);

    // A summary.json that is no JSON object is not a summary: replaced, not kept.
    const fs::path own = t.path / "own";
    fs::create_directories(own);
    std::ofstream(own / "summary.json") << "old";
    ASSERT_EQ(runQuiet("axis " + kMesh + " -l 2" + t.cache() + " -o " + shellQuote(own.string())), 0);
    EXPECT_EQ(nlohmann::json::parse(slurp(own / "summary.json")).at("command"), "axis");
    EXPECT_FALSE(fs::exists(own / "summary.earlier.json"));
    // One without a command (an older version's) is kept as summary.earlier.json.
    std::ofstream(own / "summary.json") << R"({"level": 2})";
    ASSERT_EQ(runQuiet("axis " + kMesh + " -l 2" + t.cache() + " -o " + shellQuote(own.string())), 0);
    EXPECT_EQ(nlohmann::json::parse(slurp(own / "summary.earlier.json")).at("level"), 2);
}

// Issue 22: a 50 MB path came back whole in the error line; now its ends are shown.
TEST(AxisCli, AnErrorLineStaysShortWhateverThePath) {
    const std::string longPath = "/tmp/" + std::string(100000, 'a') + ".off";
    const CliResult r = runCli("validate " + longPath);
    EXPECT_EQ(r.exitCode, 2);
    const auto e = lines(r.err);
    ASSERT_EQ(e.size(), 1u);
    EXPECT_LT(e[0].size(), 400u);
    EXPECT_NE(e[0].find("(100009 characters)"), std::string::npos) << e[0];
    // CLI11's sign checks quoted the largest double in full (309 digits).
    for (const std::string& bad : {"-j -1 validate " + kMesh, "sample " + kMesh + " --triangles -5 -o /tmp/never"}) {
        const CliResult s = runCli(bad);
        EXPECT_EQ(s.exitCode, 2) << bad;
        ASSERT_EQ(lines(s.err).size(), 1u) << s.err;
        EXPECT_LT(s.err.size(), 120u) << s.err;
        EXPECT_NE(s.err.find("must be a number >"), std::string::npos) << s.err;
        EXPECT_NE(s.err.find(", got -"), std::string::npos) << s.err;
    }
}

// --spheres N: more than the bounded spheres of a side writes all of them; a side without
// any (the outside of a convex surface: every outer sphere is unbounded) gets no file rather
// than an empty one; N beyond the stated maximum is an error before any computation.
TEST(AxisCli, SphereMeshesCoverTheBoundedSpheresAndNothingEmpty) {
    TempDir t;
    const std::string ico = (t.path / "ico.off").string();
    ASSERT_EQ(runQuiet("generate icosphere --level 1 -o " + ico), 0);
    const fs::path out = t.path / "o";
    ASSERT_EQ(runQuiet("axis " + ico + " -l 2 --no-cache -o " + out.string() + " --spheres 10000"), 0);
    const nlohmann::json j = nlohmann::json::parse(slurp(out / "summary.json"));
    const nlohmann::json& inner = j["medial_axis"]["inner"]["status"];
    const nlohmann::json& outer = j["medial_axis"]["outer"]["status"];
    long innerBounded = 0;
    for (const auto& [status, n] : inner.items())
        if (status != "unbounded") innerBounded += n.get<long>();
    ASSERT_GT(innerBounded, 0);
    ASSERT_LT(innerBounded, 10000);
    EXPECT_EQ(outer.value("unbounded", 0L), j["medial_axis"]["outer"]["spheres"].get<long>());  // convex
    EXPECT_EQ(j["sphere_meshes"]["inner"].get<long>(), innerBounded);
    EXPECT_EQ(j["sphere_meshes"]["outer"].get<long>(), 0);
    EXPECT_FALSE(fs::exists(out / "spheres_outer_mesh.obj"));
    // One 162-vertex icosphere per bounded inner sphere.
    std::istringstream obj(slurp(out / "spheres_inner_mesh.obj"));
    long vertices = 0;
    for (std::string line; std::getline(obj, line);) vertices += line.rfind("v ", 0) == 0;
    EXPECT_EQ(vertices, 162 * innerBounded);

    const CliResult r = runCli("axis " + ico + " -l 2 --no-cache -o " + (t.path / "x").string() + " --spheres 1000000000");
    EXPECT_EQ(r.exitCode, 2);
    const std::vector<std::string> err = lines(r.err);
    ASSERT_EQ(err.size(), 1u) << r.err;
    EXPECT_EQ(err[0], "medialoop: error: --spheres: number of sphere meshes must be in [0, 10000], got 1000000000");
    EXPECT_FALSE(fs::exists(t.path / "x"));
}

// SIGTERM or SIGINT during the computation: the command stops within a progress step, says so
// on one line, exits 130 and leaves no output folder, temporary or cache entry behind.
TEST(AxisCli, SignalStopsTheComputationAndWritesNothing) {
    TempDir t;
    for (const char* sig : {"TERM", "INT"}) {
        const fs::path out = t.path / (std::string("out-") + sig), err = t.path / "err.txt";
        const std::string cmd = "timeout --preserve-status -s " + std::string(sig) + " 2 " + shellQuote(MEDIALOOP_CLI) +
                                " -q axis " + shellQuote(kMesh) + " -l 16 --no-cache -o " + shellQuote(out.string()) +
                                " > /dev/null 2> " + shellQuote(err.string());
        const auto t0 = std::chrono::steady_clock::now();
        const int rc = std::system(cmd.c_str());
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        ASSERT_TRUE(WIFEXITED(rc)) << sig;
        EXPECT_EQ(WEXITSTATUS(rc), 130) << sig << ": " << slurp(err);
        EXPECT_LT(s, 4.0) << sig << ": did not stop within 2 s of the signal";  // the l = 16 axis takes ~20 s
        const std::vector<std::string> msg = lines(slurp(err));
        ASSERT_EQ(msg.size(), 1u) << slurp(err);
        EXPECT_NE(msg[0].find("interrupted"), std::string::npos) << msg[0];
        EXPECT_FALSE(fs::exists(out)) << sig;
    }
}

// The output files are published as a set (base/OutputFolder.h): SIGTERM at any moment of a
// run, in the computation or while the files are written, leaves the folder either with every
// new file or exactly as it was, and no staging folder or temporary anywhere.
TEST(AxisCli, OutputsAppearAllOrNoneWhenASignalArrivesAnyTime) {
    TempDir t;
    const fs::path out = t.path / "out";
    const std::string run = shellQuote(MEDIALOOP_CLI) + " -q axis " + shellQuote(kMesh) + " -l 4 --spheres 1000" +
                            t.cache() + " -o " + shellQuote(out.string()) + " > /dev/null 2>&1";
    ASSERT_EQ(std::system(run.c_str()), 0);  // fills the cache: every later run is load + write
    const std::set<std::string> all = [&] {
        std::set<std::string> names;
        for (const auto& e : fs::directory_iterator(out)) names.insert(e.path().filename().string());
        return names;
    }();
    ASSERT_TRUE(all.count("spheres_outer_mesh.obj") && all.count("summary.json"));
    auto reset = [&] {
        fs::remove_all(out);
        fs::create_directories(out);
        std::ofstream(out / "keep.txt") << "mine";
        std::ofstream(out / "summary.json") << "old";
    };
    auto listing = [&](const fs::path& dir) {
        std::set<std::string> names;
        for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
        return names;
    };
    // The shorter of two runs: one slowed by a busy machine would put every signal too late.
    double full = 1e9;
    for (int run_ = 0; run_ < 2; ++run_) {
        reset();
        const auto t0 = std::chrono::steady_clock::now();
        ASSERT_EQ(std::system(run.c_str()), 0);
        full = std::min(full, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    int stopped = 0, finished = 0;
    for (double f : {0.1, 0.2, 0.5, 0.8, 0.95}) {
        reset();
        char delay[32];
        std::snprintf(delay, sizeof delay, "%.3f", f * full);
        const int rc = std::system(("timeout --preserve-status -s TERM " + std::string(delay) + " " + run).c_str());
        ASSERT_TRUE(WIFEXITED(rc)) << delay;
        const std::set<std::string> now = listing(out);
        if (WEXITSTATUS(rc) == 0) {
            ++finished;
            std::set<std::string> expected = all;
            expected.insert("keep.txt");
            EXPECT_EQ(now, expected) << "finished at " << delay << " s";
            EXPECT_NE(slurp(out / "summary.json"), "old");
        } else {
            ++stopped;
            EXPECT_EQ(WEXITSTATUS(rc), 130) << delay;
            EXPECT_EQ(now, (std::set<std::string>{"keep.txt", "summary.json"})) << "stopped at " << delay << " s";
            EXPECT_EQ(slurp(out / "summary.json"), "old");
        }
        for (const fs::path& dir : {out, t.path})
            for (const std::string& name : listing(dir))
                EXPECT_TRUE(name.rfind(".medialoop-tmp-", 0) != 0 && name.find(".tmp") == std::string::npos)
                    << name << " left in " << dir << " (signal at " << delay << " s)";
    }
    std::printf("run of %.2f s: %d signals stopped it, %d came too late\n", full, stopped, finished);
    EXPECT_GE(stopped, 2);
}

// --progress: with stderr not a terminal (a log), a slow stage prints "medialoop: STAGE NN%
// (T s)" per 10 percent, in order, up to 100 %; stdout (here the JSON summary) is untouched.
// Without it a log gets at most one "STAGE ..." line per slow stage and no percentages.
TEST(AxisCli, ProgressLinesGoToStderrAndLeaveTheJsonAlone) {
    TempDir t;
    // Lines start once a stage has run for MEDIALOOP_PROGRESS_AFTER seconds (1 by default): at 0
    // every stage draws, however fast the machine.
    setenv("MEDIALOOP_PROGRESS_AFTER", "0", 1);
    const CliResult r = runCli("--json --progress axis " + kMesh + " -l 6 --no-cache -o " + t.str("o"));
    unsetenv("MEDIALOOP_PROGRESS_AFTER");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json summary = nlohmann::json::parse(r.out);
    EXPECT_TRUE(summary.contains("medial_axis")) << r.out;
    const std::regex line(R"(medialoop: medial spheres +(\d+)% \((\d+\.\d) s(, about (\d+) s left)?\))");
    std::vector<int> percents;
    std::vector<std::pair<int, double>> finishes;  // (percent, elapsed + time left) per line
    double total = 0;
    for (const std::string& l : lines(r.err)) {
        std::smatch m;
        if (!std::regex_match(l, m, line)) continue;
        const int percent = std::stoi(m[1].str());
        percents.push_back(percent);
        const double elapsed = std::stod(m[2].str());
        // From 10 % to 90 % each line says how long is left; at 100 % none does.
        EXPECT_EQ(m[4].matched, percent >= 10 && percent < 100) << l;
        if (m[4].matched) finishes.emplace_back(percent, elapsed + std::stod(m[4].str()));
        if (percent == 100) total = elapsed;
    }
    // From 30 % on, elapsed + left lands within a factor 2 of the stage's real length (each
    // foot point costs about the same).
    for (const auto& [percent, finish] : finishes) {
        if (percent < 30 || total <= 2) continue;
        EXPECT_NEAR(std::log2(std::max(finish, 0.5) / total), 0.0, 1.0) << "at " << percent << "%\n" << r.err;
    }
    ASSERT_GE(percents.size(), 3u) << r.err;
    for (std::size_t i = 1; i < percents.size(); ++i) EXPECT_GT(percents[i], percents[i - 1]) << r.err;
    EXPECT_EQ(percents.back(), 100) << r.err;
    for (int p : percents) EXPECT_EQ(p % 10, 0) << r.err;

    const CliResult quiet = runCli("--json axis " + kMesh + " -l 6 --no-cache -o " + t.str("o2"));
    ASSERT_EQ(quiet.exitCode, 0) << quiet.err;
    EXPECT_EQ(quiet.err.find('%'), std::string::npos) << quiet.err;
}

// Issue 22: `generate torus --R inf` wrote "inf -nan" coordinates with exit 0 (and --R 1e308
// a mesh whose diagonal is inf); CLI::Range let --delta nan through (NaN compares false both
// ways). Each is one line and exit 2, with nothing written.
TEST(AxisCli, NonFiniteSizesAndNanOptionsAreOneLineErrors) {
    TempDir t;
    for (const std::string& args : {std::string("generate torus --R inf -o ") + shellQuote(t.str("a.obj")),
                                    std::string("generate torus --R 1e308 --r 1e307 -o ") + shellQuote(t.str("b.obj")),
                                    std::string("generate cuboid --sx nan -o ") + shellQuote(t.str("c.obj")),
                                    "sample " + kMesh + " --delta nan" + t.cache() + " -o " + shellQuote(t.str("d")),
                                    "axis " + kMesh + " --lfs-error-target nan" + t.cache() + " -o " + shellQuote(t.str("e"))}) {
        SCOPED_TRACE(args);
        const CliResult r = runCli(args);
        EXPECT_EQ(r.exitCode, 2);
        EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
    }
    for (const char* f : {"a.obj", "b.obj", "c.obj", "d", "e"}) EXPECT_FALSE(fs::exists(t.path / f)) << f;
}
