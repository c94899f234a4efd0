// `medialoop remesh` end to end: remesh.obj closed and oriented with the summary's counts, the
// PMP checks and angle statistics in the summary, a clean eps-sample analysis, and rejected
// parameters (one line, exit 2, nothing written).
#include "support/Cli.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace mltest;

namespace {
const std::string kEight = std::string(MEDIALOOP_ASSETS_DIR) + "/eight400.off";
}  // namespace

TEST(RemeshCli, WritesAClosedWellShapedEpsSample) {
    TempDir t;
    ASSERT_EQ(runQuiet("remesh " + kEight + " -l 3 --eps 1 --analysis-level 40" + t.cache() + " -o " + t.str("o")), 0);
    const nlohmann::json j = nlohmann::json::parse(slurp(t.path / "o" / "summary.json"));
    const auto& r = j.at("remesh");
    EXPECT_TRUE(r.at("closed").get<bool>() && r.at("manifold").get<bool>() && r.at("outward").get<bool>());
    EXPECT_FALSE(r.at("self_intersecting").get<bool>());
    EXPECT_GE(r.at("fraction_min_angle_at_least_25").get<double>(), 0.99);
    EXPECT_EQ(j.at("analysis").at("violations").get<long>(), 0);
    EXPECT_TRUE(j.at("certificate").at("certified").get<bool>());
    EXPECT_GE(j.at("certificate").at("rounds").size(), 1u);
    std::map<std::pair<long, long>, int> directed;
    long v = 0, f = 0;
    for (const std::string& l : lines(slurp(t.path / "o" / "remesh.obj"))) {
        if (l.rfind("v ", 0) == 0) ++v;
        if (l.rfind("f ", 0) != 0) continue;
        ++f;
        std::istringstream in(l.substr(2));
        long a, b, c;
        in >> a >> b >> c;
        ++directed[{a, b}], ++directed[{b, c}], ++directed[{c, a}];
    }
    EXPECT_EQ(v, r.at("vertices").get<long>());
    EXPECT_EQ(f, r.at("triangles").get<long>());
    long bad = 0;
    for (const auto& [e, n] : directed) bad += n != 1 || directed.count({e.second, e.first}) != 1;
    EXPECT_EQ(bad, 0);
}

TEST(RemeshCli, BadParametersFailWithOneLineAndWriteNothing) {
    TempDir t;
    const fs::path err = t.path / "err.txt";
    for (const std::string args : {"--eps 0", "--eps 1 --triangles 100", "--eps 1 --facet-angle 40",
                                   "--triangles 0", "--eps 1 --domain-level 40", "--triangles 100 --size-scale 0.3",
                                   "--eps 1 --rounds 0", "--triangles 3000 --no-certify", "--eps 0.001"}) {
        EXPECT_EQ(runQuiet("remesh " + kEight + " -l 3 " + args + t.cache() + " -o " + t.str("o"), err), 2) << args;
        const std::vector<std::string> msg = lines(slurp(err));
        ASSERT_EQ(msg.size(), 1u) << slurp(err);
        EXPECT_EQ(msg[0].rfind("medialoop: error: ", 0), 0u) << msg[0];
    }
    EXPECT_FALSE(fs::exists(t.path / "o"));
}

// Issue 22: `--triangles 10` exited 0 with a mesh of 90-224 triangles (sample refuses a budget
// below eps = 1); now the smallest count reached is the error's advice. Also --domain-level 1
// said "internal error: a vertex far from the limit surface".
TEST(RemeshCli, ATriangleBudgetBelowTheCoarsestMeshIsAnError) {
    TempDir t;
    const CliResult r = runCli("-q remesh " + kEight + " -l 3 --triangles 10" + t.cache() + " -o " + t.str("o"));
    EXPECT_EQ(r.exitCode, 2) << r.err;
    const auto e = lines(r.err);
    ASSERT_EQ(e.size(), 1u) << r.err;
    EXPECT_NE(e[0].find("--triangles 10: the remesh comes no closer than "), std::string::npos) << e[0];
    EXPECT_FALSE(fs::exists(t.path / "o"));
}

// Issue 22: remesh of a valid mesh scaled by 1e25 or 1e-12 stuck at "Delaunay refinement
// (round 1) 0%" and ignored SIGTERM (the unscaled one remeshes in seconds); at 1e-29 it ran
// into its query limit blaming lfs. Mesh_3 now works in units of D: the same mesh at any
// scale, the same triangles up to round-off.
TEST(RemeshCli, ScaleInvariantFrom1eMinus29To1e25) {
    TempDir t;
    auto scaledCopy = [&](double s) {
        // The OFF's vertex lines scaled (the file is "OFF", "V F 0", V vertex lines, faces).
        std::istringstream in(slurp(kEight));
        std::ostringstream out;
        std::string magic;
        long v = 0, f = 0, e = 0;
        in >> magic >> v >> f >> e;
        out.precision(17);
        out << "OFF\n" << v << " " << f << " 0\n";
        for (long i = 0; i < v; ++i) {
            double x, y, z;
            in >> x >> y >> z;
            out << x * s << " " << y * s << " " << z * s << "\n";
        }
        out << in.rdbuf();
        std::ostringstream name;
        name << "scaled" << s << ".off";
        const std::string path = t.str(name.str());
        writeText(path, out.str());
        return path;
    };
    auto triangles = [&](const std::string& mesh, const std::string& name) {
        const std::string cmd = "timeout -s KILL 300 " + shellQuote(MEDIALOOP_CLI) + " -q remesh " + shellQuote(mesh) +
                                " -l 2 --eps 1 --analysis-level 4" + t.cache() + " -o " + shellQuote(t.str(name)) +
                                " > /dev/null 2>&1 < /dev/null";
        EXPECT_EQ(std::system(cmd.c_str()), 0) << name;
        return nlohmann::json::parse(slurp(t.path / name / "summary.json")).at("remesh").at("triangles").get<long>();
    };
    const long reference = triangles(kEight, "unscaled");
    for (double s : {1e25, 1e-12, 1e-29}) {
        SCOPED_TRACE(s);
        std::ostringstream name;
        name << "s" << s;
        const long n = triangles(scaledCopy(s), name.str());
        EXPECT_NEAR(double(n), double(reference), 0.03 * double(reference));
    }
}
