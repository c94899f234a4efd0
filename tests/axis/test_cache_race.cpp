// Batch runs share one cache folder: two processes computing and writing the same cache entry
// at the same time must both succeed, leave one whole entry and no temporaries behind.
#include "support/Cli.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace fs = std::filesystem;
using namespace mltest;

TEST(CacheRace, TwoProcessesWritingOneKey) {
    const std::string mesh = shellQuote(asset("eight400.off"));
    const std::string cli = shellQuote(MEDIALOOP_CLI);
    for (int round = 0; round < 3; ++round) {
        TempDir t;
        const std::string cache = shellQuote((t.path / "cache").string());
        auto run = [&](const std::string& out) {
            return cli + " -q -j 1 axis " + mesh + " -l 2 --cache-dir " + cache + " -o " + shellQuote((t.path / out).string()) +
                   " </dev/null >/dev/null 2>&1";
        };
        // Same mesh, same parameters, same key: started together, they finish and write together.
        const std::string race = "sh -c " + shellQuote(run("a") + " & a=$!; " + run("b") + " & b=$!; wait $a; ra=$?; wait $b; rb=$?; exit $((ra | rb))");
        const int rc = std::system(race.c_str());
        ASSERT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 0) << "round " << round;
        int entries = 0;
        for (const auto& e : fs::directory_iterator(t.path / "cache")) {
            const std::string name = e.path().filename().string();
            EXPECT_EQ(name.find(".tmp"), std::string::npos) << "temporary left behind: " << name;
            ++entries;
        }
        EXPECT_EQ(entries, 2);  // the spheres' and the lfs refinement's
        EXPECT_EQ(slurp(t.path / "a" / "spheres_inner.csv"), slurp(t.path / "b" / "spheres_inner.csv"));
        EXPECT_EQ(slurp(t.path / "a" / "ma_inner.ma"), slurp(t.path / "b" / "ma_inner.ma"));
        // The entry is whole: a third run reads it (its checksum passes) and agrees.
        ASSERT_EQ(std::system(run("c").c_str()), 0);
        EXPECT_NE(slurp(t.path / "c" / "summary.json").find("\"from_cache\": true"), std::string::npos);
        EXPECT_EQ(slurp(t.path / "a" / "spheres_inner.csv"), slurp(t.path / "c" / "spheres_inner.csv"));
        EXPECT_EQ(slurp(t.path / "a" / "ma_inner.ma"), slurp(t.path / "c" / "ma_inner.ma"));
    }
}
