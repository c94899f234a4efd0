// Issue 22: the cache folder is writable by anyone who can write the user's files, so its
// entries are input. An entry rewritten with NaN or 1e300 sphere centres and a recomputed
// checksum killed `sample` with SIGFPE inside a CGAL query; a FIFO at an entry's path blocked
// every run for ever. Both must be misses: the run recomputes, succeeds and says so.
#include "support/Cli.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace mltest;

namespace {

// The entry format's checksum (64-bit FNV-1a over everything before it), as an attacker
// would recompute it.
std::uint64_t fnv1a(const std::vector<unsigned char>& b, std::size_t n) {
    std::uint64_t h = 1469598103934665603ull;
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
    return h;
}

fs::path onlyEntry(const fs::path& cache) {
    fs::path entry;
    int n = 0;
    for (const auto& e : fs::directory_iterator(cache)) entry = e.path(), ++n;
    EXPECT_EQ(n, 1);
    return entry;
}

void rewriteFirstCentre(const fs::path& entry, double x) {
    std::vector<unsigned char> b;
    {
        std::ifstream in(entry, std::ios::binary);
        b.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    ASSERT_GT(b.size(), 48u);
    std::memcpy(b.data() + 32, &x, 8);  // header: magic, key, count, tau; then centre.x of inner sphere 0
    const std::uint64_t h = fnv1a(b, b.size() - 8);
    std::memcpy(b.data() + b.size() - 8, &h, 8);
    std::ofstream out(entry, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
}

}  // namespace

TEST(CacheHostile, ForgedEntriesAndFifosAreMissesNotCrashesOrHangs) {
    TempDir t;
    const std::string mesh = shellQuote(asset("eight400.off"));
    const std::string cache = " --cache-dir " + shellQuote(t.str("cache"));
    auto axis = [&](const std::string& out) {
        return runCli("-q -j 1 axis " + mesh + " -l 2" + cache + " -o " + shellQuote(t.str(out)));
    };
    ASSERT_EQ(axis("first").exitCode, 0);
    const fs::path entry = onlyEntry(t.path / "cache");
    const std::string reference = slurp(t.path / "first" / "spheres_inner.csv");
    ASSERT_FALSE(reference.empty());
    int round = 0;
    for (const double forged : {std::numeric_limits<double>::quiet_NaN(), 1e300, -std::numeric_limits<double>::infinity()}) {
        SCOPED_TRACE(forged);
        rewriteFirstCentre(entry, forged);
        const std::string out = "forged" + std::to_string(round++);
        const CliResult r = runCli("-q -j 1 sample " + mesh + " -l 2 --eps 1" + cache + " -o " + shellQuote(t.str(out)));
        EXPECT_EQ(r.exitCode, 0) << r.err;
        const CliResult a = axis(out + "-axis");
        ASSERT_EQ(a.exitCode, 0) << a.err;
        // Recomputed (the forged entry was replaced by a whole one), and the same spheres.
        EXPECT_EQ(slurp(t.path / (out + "-axis") / "spheres_inner.csv"), reference);
    }
    // A FIFO where the entry would be: opening it for reading would block for ever.
    fs::remove(entry);
    ASSERT_EQ(mkfifo(entry.c_str(), 0600), 0);
    const CliResult f = runCli("-q -j 1 axis " + mesh + " -l 2" + cache + " -o " + shellQuote(t.str("fifo")));
    EXPECT_EQ(f.exitCode, 0) << f.err;
    EXPECT_NE(slurp(t.path / "fifo" / "summary.json").find("\"from_cache\": false"), std::string::npos);
    EXPECT_EQ(slurp(t.path / "fifo" / "spheres_inner.csv"), reference);
}
