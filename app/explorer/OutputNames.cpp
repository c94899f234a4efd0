#include "OutputNames.h"

#include <cstdio>
#include <filesystem>
#include <set>
#include <stdexcept>

namespace explorer {

namespace fs = std::filesystem;

namespace {

std::string numbered(const std::string& stem, int n) {
    char num[16];
    std::snprintf(num, sizeof num, "-%03d", n);
    return stem + num;
}

fs::path absoluteDir(const std::string& dir) {
    std::error_code ec;
    fs::path d = fs::absolute(dir.empty() ? fs::path(".") : fs::path(dir), ec);
    return d.lexically_normal();
}

constexpr int kMaxNumber = 100000;

}  // namespace

std::string numberedPath(const std::string& dir, const std::string& stem, const std::string& ext) {
    const fs::path d = absoluteDir(dir);
    std::error_code ec;
    for (int n = 1; n < kMaxNumber; ++n) {
        const fs::path p = d / (numbered(stem, n) + ext);
        if (!fs::exists(p, ec)) return p.string();
    }
    throw std::runtime_error("no free file name " + (d / (stem + "-NNN" + ext)).string());
}

std::string numberedPrefix(const std::string& dir, const std::string& stem) {
    const fs::path d = absoluteDir(dir);
    // The numbers already used by any file STEM-NNN-* or STEM-NNN.* in DIR.
    std::set<int> used;
    std::error_code ec;
    for (fs::directory_iterator it(d, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.size() < stem.size() + 5 || name.compare(0, stem.size() + 1, stem + "-") != 0) continue;
        int n = 0;
        char sep = 0;
        if (std::sscanf(name.c_str() + stem.size() + 1, "%d%c", &n, &sep) == 2 && (sep == '-' || sep == '.'))
            used.insert(n);
    }
    for (int n = 1; n < kMaxNumber; ++n)
        if (!used.count(n)) return (d / numbered(stem, n)).string();
    throw std::runtime_error("no free file prefix " + (d / (stem + "-NNN")).string());
}

}  // namespace explorer
