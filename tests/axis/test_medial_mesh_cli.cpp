// `medialoop medial-mesh` end to end: the .ma file in Q-MAT's layout (counts in its first line,
// indices from 0, every triangle's edges listed), the .ply with the same spheres, the summary's
// topology, and rejected parameters (one line, exit 2, nothing written).
#include "support/Cli.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace mltest;

namespace {
const std::string kTorusGenus2 = std::string(MEDIALOOP_ASSETS_DIR) + "/eight400.off";
}  // namespace

TEST(MedialMeshCli, WritesQmatsLayoutAndTheTopologyOfTheSolid) {
    TempDir t;
    ASSERT_EQ(runQuiet("medial-mesh " + kTorusGenus2 + " -l 3 --side both" + t.cache() + " -o " + t.str("o")), 0);
    const nlohmann::json j = nlohmann::json::parse(slurp(t.path / "o" / "summary.json"));
    const auto& inner = j.at("medial_mesh").at("inner");
    EXPECT_EQ(inner.at("topology").at("euler_characteristic").get<int>(), -1);  // 1 - g, g = 2
    EXPECT_EQ(inner.at("topology").at("components").get<int>(), 1);
    EXPECT_EQ(inner.at("self_intersections").get<long>(), 0);
    EXPECT_EQ(j.at("medial_mesh").at("outer").at("self_intersections").get<long>(), 0);

    const std::vector<std::string> ma = lines(slurp(t.path / "o" / "medial_inner.ma"));
    ASSERT_FALSE(ma.empty());
    long nv = 0, ne = 0, nf = 0;
    std::istringstream(ma[0]) >> nv >> ne >> nf;
    EXPECT_EQ(nv, inner.at("topology").at("vertices").get<long>());
    EXPECT_EQ(nf, inner.at("topology").at("triangles").get<long>());
    ASSERT_EQ(long(ma.size()), 1 + nv + ne + nf);
    std::set<std::array<long, 2>> edges;
    for (long i = 1 + nv; i < 1 + nv + ne; ++i) {
        std::istringstream in(ma[std::size_t(i)]);
        std::string tag;
        long a = -1, b = -1;
        in >> tag >> a >> b;
        ASSERT_EQ(tag, "e");
        ASSERT_TRUE(a >= 0 && a < b && b < nv) << ma[std::size_t(i)];
        edges.insert({a, b});
    }
    for (long i = 1 + nv + ne; i < long(ma.size()); ++i) {
        std::istringstream in(ma[std::size_t(i)]);
        std::string tag;
        std::array<long, 3> f{};
        in >> tag >> f[0] >> f[1] >> f[2];
        ASSERT_EQ(tag, "f");
        for (int k = 0; k < 3; ++k) {
            ASSERT_TRUE(f[std::size_t(k)] >= 0 && f[std::size_t(k)] < nv);
            const long a = f[std::size_t(k)], b = f[std::size_t((k + 1) % 3)];
            EXPECT_TRUE(edges.count({std::min(a, b), std::max(a, b)})) << ma[std::size_t(i)];
        }
    }
    // The .ply holds the same spheres: the radius of vertex 0 in both files.
    const std::vector<std::string> ply = lines(slurp(t.path / "o" / "medial_inner.ply"));
    std::size_t header = 0;
    while (header < ply.size() && ply[header] != "end_header") ++header;
    ASSERT_LT(header + 1, ply.size());
    double x, y, z, r, x2, y2, z2, r2;
    std::string tag;
    std::istringstream(ma[1]) >> tag >> x >> y >> z >> r;
    std::istringstream(ply[header + 1]) >> x2 >> y2 >> z2 >> r2;
    EXPECT_EQ(r, r2);
    EXPECT_EQ(x, x2);
    EXPECT_TRUE(fs::exists(t.path / "o" / "medial_outer.obj"));
}

TEST(MedialMeshCli, BadParametersFailWithOneLineAndWriteNothing) {
    TempDir t;
    const fs::path err = t.path / "err.txt";
    for (const std::string args : {"--side middle", "-l 0", "--tol-exp 99"}) {
        EXPECT_EQ(runQuiet("medial-mesh " + kTorusGenus2 + " " + args + t.cache() + " -o " + t.str("o"), err), 2) << args;
        const std::vector<std::string> msg = lines(slurp(err));
        ASSERT_EQ(msg.size(), 1u) << slurp(err);
        EXPECT_EQ(msg[0].rfind("medialoop: error: ", 0), 0u) << msg[0];
        EXPECT_FALSE(fs::exists(t.path / "o")) << args;
    }
}

TEST(StudyMatCli, WritesTheCurveWithTheTopologyKept) {
    TempDir t;
    ASSERT_EQ(runQuiet("study mat " + kTorusGenus2 + " -l 3 --spheres 60,300 --no-plots" + t.cache() + " -o " + t.str("o")), 0);
    const std::vector<std::string> csv = lines(slurp(t.path / "o" / "mat.csv"));
    ASSERT_EQ(csv.size(), 4u);  // header, the full mesh, two counts
    const nlohmann::json j = nlohmann::json::parse(slurp(t.path / "o" / "summary.json"));
    const auto& rows = j.at("rows");
    ASSERT_EQ(rows.size(), 3u);
    for (const auto& r : rows) {
        EXPECT_EQ(r.at("topology").at("euler_characteristic").get<int>(), -1) << r.dump();
        EXPECT_EQ(r.at("self_intersections").get<long>(), 0) << r.dump();
    }
    EXPECT_EQ(rows[2].at("topology").at("vertices").get<int>(), 300);
    // Fewer spheres, a coarser envelope.
    EXPECT_LT(rows[0].at("envelope").at("hausdorff_D").get<double>(), rows[1].at("envelope").at("hausdorff_D").get<double>());
    const fs::path err = t.path / "err.txt";
    EXPECT_EQ(runQuiet("study mat " + kTorusGenus2 + " -l 3 --spheres 300,60" + t.cache() + " -o " + t.str("p"), err), 2);
    EXPECT_EQ(lines(slurp(err)).size(), 1u);
    EXPECT_FALSE(fs::exists(t.path / "p"));
}
