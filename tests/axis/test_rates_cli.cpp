// `medialoop rates` end to end: the files and their formats (rates a renderer can feed to
// Bfr, one rate per control edge), a closed rates_mesh.obj with the summary's triangle count
// and a clean eps-sample check, the mean variant, and rejected parameters.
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
nlohmann::json readJson(const fs::path& p) { return nlohmann::json::parse(slurp(p)); }
std::vector<std::string> split(const std::string& line, char sep) {
    std::vector<std::string> out;
    std::istringstream in(line);
    for (std::string f; std::getline(in, f, sep);)
        if (!f.empty()) out.push_back(f);
    return out;
}
}  // namespace

TEST(RatesCli, WritesRatesMeshAndACleanAnalysis) {
    TempDir t;
    ASSERT_EQ(runQuiet("rates " + kEight + " -l 3 --eps 1 --delta 0.02 --analysis-level 40 " + t.cache() + " -o " + t.str("o")), 0);
    for (const char* f : {"rates.csv", "rates.json", "rates_mesh.obj", "summary.json"})
        ASSERT_TRUE(fs::exists(t.path / "o" / f)) << f;
    const nlohmann::json j = readJson(t.path / "o" / "summary.json");
    EXPECT_EQ(j.at("rates").at("from"), "min");
    EXPECT_EQ(j.at("analysis").at("violations").get<long>(), 0);
    EXPECT_LT(j.at("analysis").at("ratio_max").get<double>(), 1.0);
    EXPECT_EQ(j.at("rates").at("facets_failing_at_rate_cap").get<long>(), 0);
    const long triangles = j.at("mesh").at("triangles"), vertices = j.at("mesh").at("vertices");

    // OBJ: closed and consistently oriented (each directed edge once, its reverse once).
    std::map<std::pair<long, long>, int> directed;
    long v = 0, f = 0;
    for (const std::string& l : lines(slurp(t.path / "o" / "rates_mesh.obj"))) {
        if (l.rfind("v ", 0) == 0) ++v;
        if (l.rfind("f ", 0) != 0) continue;
        ++f;
        std::vector<long> idx;
        for (const std::string& w : split(l.substr(2), ' ')) idx.push_back(std::stol(w));  // "i" or "i//i"
        ASSERT_EQ(idx.size(), 3u) << l;
        for (int i = 0; i < 3; ++i) ++directed[{idx[i], idx[(i + 1) % 3]}];
    }
    EXPECT_EQ(v, vertices);
    EXPECT_EQ(f, triangles);
    long bad = 0;
    for (const auto& [e, n] : directed) {
        auto rev = directed.find({e.second, e.first});
        bad += n != 1 || rev == directed.end() || rev->second != 1;
    }
    EXPECT_EQ(bad, 0);

    // rates.json: per face the edge rates are those of its control edges, shared by both faces.
    const nlohmann::json r = readJson(t.path / "o" / "rates.json");
    std::map<std::pair<long, long>, int> edgeRate;
    for (const auto& e : r.at("edges")) edgeRate[{e.at("vertices")[0], e.at("vertices")[1]}] = e.at("rate");
    ASSERT_EQ(r.at("faces").size(), 398u);
    long mismatches = 0, csvRows = 0;
    for (const auto& face : r.at("faces")) {
        const auto& c = face.at("corners");
        for (int j2 = 0; j2 < 3; ++j2) {
            const long a = c[j2], b = c[(j2 + 1) % 3];
            mismatches += edgeRate.at({std::min(a, b), std::max(a, b)}) != face.at("edge_rates")[j2].get<int>();
            mismatches += face.at("edge_rates")[j2].get<int>() < face.at("inner_rate").get<int>();
        }
    }
    EXPECT_EQ(mismatches, 0);
    EXPECT_EQ(edgeRate.size(), 597u);  // E = 3F/2
    const std::vector<std::string> csv = lines(slurp(t.path / "o" / "rates.csv"));
    EXPECT_EQ(csv.at(0), "patch,v0,v1,v2,rate,edge0,edge1,edge2,lfs_min,lfs_mean,patch_radius,triangles");
    long sum = 0;
    for (std::size_t i = 1; i < csv.size(); ++i, ++csvRows) sum += std::stol(split(csv[i], ',').back());
    EXPECT_EQ(csvRows, 398);
    EXPECT_EQ(sum, triangles);

    // The mean variant: no more triangles than the certified one.
    ASSERT_EQ(runQuiet("rates " + kEight + " -l 3 --eps 1 --delta 0.02 --from mean --analysis-level 0 " + t.cache() + " -o " +
                       t.str("m")),
              0);
    const nlohmann::json m = readJson(t.path / "m" / "summary.json");
    EXPECT_EQ(m.at("rates").at("from"), "mean");
    EXPECT_LE(m.at("mesh").at("triangles").get<long>(), triangles);
    EXPECT_TRUE(m.at("analysis").is_null());
}

TEST(RatesCli, BadParametersFailWithOneLineAndWriteNothing) {
    TempDir t;
    const fs::path err = t.path / "err.txt";
    for (const std::string args : {"--eps 0.5 --from median", "--eps 0", "--eps 1.5", "--eps 0.5 --max-rate 0",
                                   "--eps 0.5 --max-rate 5000", "--eps 0.5 --analysis-level -1",
                                   // Issue 22: exited 0 with 338 facets no rate up to the cap certified.
                                   "--eps 0.5 --max-rate 1"}) {
        EXPECT_EQ(runQuiet("rates " + kEight + " -l 3 " + args + t.cache() + " -o " + t.str("o"), err), 2) << args;
        const std::vector<std::string> msg = lines(slurp(err));
        ASSERT_EQ(msg.size(), 1u) << slurp(err);
        EXPECT_EQ(msg[0].rfind("medialoop: error: ", 0), 0u) << msg[0];
    }
    EXPECT_EQ(runQuiet("rates " + std::string(MEDIALOOP_TEST_DATA_DIR) + "/does-not-exist.off --eps 0.5" + t.cache() +
                           " -o " + t.str("o"),
                       err),
              2);
    EXPECT_FALSE(fs::exists(t.path / "o"));
}
