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

// The one entry whose name starts with PREFIX ("axis-": spheres, "refine-": the lfs refinement).
fs::path onlyEntry(const fs::path& cache, const std::string& prefix = "axis-") {
    fs::path entry;
    int n = 0;
    for (const auto& e : fs::directory_iterator(cache))
        if (e.path().filename().string().rfind(prefix, 0) == 0) entry = e.path(), ++n;
    EXPECT_EQ(n, 1) << prefix;
    return entry;
}

std::vector<unsigned char> readBytes(const fs::path& entry) {
    std::ifstream in(entry, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Puts VALUE's bytes at OFFSET and recomputes the checksum, as an attacker would.
template <class T> void forge(const fs::path& entry, std::size_t offset, T value) {
    std::vector<unsigned char> b = readBytes(entry);
    ASSERT_GE(b.size(), offset + sizeof value + 8);
    std::memcpy(b.data() + offset, &value, sizeof value);
    const std::uint64_t h = fnv1a(b, b.size() - 8);
    std::memcpy(b.data() + b.size() - 8, &h, 8);
    std::ofstream out(entry, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
}

void rewriteFirstCentre(const fs::path& entry, double x) {
    forge(entry, 32, x);  // header: magic, key, count, tau; then centre.x of inner sphere 0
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

// The lfs refinement's entry (refined soups and estimate) is input too: a forged point, radius
// or triangle index with a recomputed checksum is a miss, recomputed to the same soups.
TEST(CacheHostile, ForgedRefinementEntriesAreMisses) {
    TempDir t;
    const std::string mesh = shellQuote(asset("eight400.off"));
    const std::string cache = " --cache-dir " + shellQuote(t.str("cache"));
    auto axis = [&](const std::string& out) {
        return runCli("-q -j 1 axis " + mesh + " -l 2" + cache + " -o " + shellQuote(t.str(out)));
    };
    ASSERT_EQ(axis("first").exitCode, 0);
    const std::string reference = slurp(t.path / "first" / "ma_inner.ma");
    ASSERT_FALSE(reference.empty());
    // A whole entry is used: the second run does no refinement and writes the same soups.
    ASSERT_EQ(axis("cached").exitCode, 0);
    EXPECT_EQ(slurp(t.path / "cached" / "ma_inner.ma"), reference);
    EXPECT_EQ(slurp(t.path / "cached" / "summary.json").find("\"lfs refinement\""), std::string::npos);
    EXPECT_NE(slurp(t.path / "first" / "summary.json").find("\"lfs refinement\""), std::string::npos);

    const fs::path entry = onlyEntry(t.path / "cache", "refine-");
    std::uint64_t n = 0, tris = 0;
    {
        const std::vector<unsigned char> b = readBytes(entry);
        ASSERT_GT(b.size(), 40u);
        std::memcpy(&n, b.data() + 16, 8);  // magic, key; then the inner soup's point and triangle counts
        std::memcpy(&tris, b.data() + 24, 8);
    }
    ASSERT_GT(n, 0u);
    ASSERT_GT(tris, 0u);
    const std::size_t points = 40, radii = points + 24 * n, triangles = points + 32 * n;
    struct Case { const char* what; std::size_t offset; double x; std::int32_t i; };
    const Case cases[] = {
        {"NaN point", points, std::numeric_limits<double>::quiet_NaN(), 0},
        {"negative radius of an added point", radii + 8 * (n - 1), -1.0, 0},
        {"triangle index out of range", triangles + 12 * (tris - 1), 0, std::int32_t(n)},
    };
    int round = 0;
    for (const Case& c : cases) {
        SCOPED_TRACE(c.what);
        if (c.i) forge(entry, c.offset, c.i);
        else forge(entry, c.offset, c.x);
        const std::string out = "forged" + std::to_string(round++);
        const CliResult r = axis(out);
        ASSERT_EQ(r.exitCode, 0) << r.err;
        EXPECT_NE(slurp(t.path / out / "summary.json").find("\"lfs refinement\""), std::string::npos);
        EXPECT_EQ(slurp(t.path / out / "ma_inner.ma"), reference);
    }
}
