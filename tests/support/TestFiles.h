#pragma once
// Files for tests: where the data is (committed assets, CGAL's meshes unpacked into the build
// tree, the bad-input fixtures), per-test scratch folders, and reading what a run wrote.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace mltest {
namespace fs = std::filesystem;

inline std::string asset(const std::string& name) { return std::string(MEDIALOOP_ASSETS_DIR) + "/" + name; }
inline std::string cgalMesh(const std::string& name) { return std::string(MEDIALOOP_CGAL_DATA_DIR) + "/" + name; }
inline std::string testData(const std::string& rel) { return std::string(MEDIALOOP_TEST_DATA_DIR) + "/" + rel; }

inline void writeText(const fs::path& p, const std::string& text) {
    std::ofstream out(p, std::ios::binary);
    out << text;
}

inline std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

inline std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

// The comma-separated fields of a CSV line, empty ones included.
inline std::vector<std::string> fields(const std::string& line) {
    std::vector<std::string> out;
    std::istringstream in(line);
    for (std::string f; std::getline(in, f, ',');) out.push_back(f);
    return out;
}

inline std::vector<double> numbers(const std::string& line, char sep) {
    std::vector<double> out;
    std::istringstream in(line);
    for (std::string f; std::getline(in, f, sep);)
        if (!f.empty()) out.push_back(std::stod(f));
    return out;
}

// A scratch folder named after the process and the running test, removed afterwards, so
// that tests running in parallel (ctest -j) never share files.
struct TempDir {
    fs::path path;
    // NAME empty: the running test's name.
    explicit TempDir(std::string name = "") {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        if (name.empty()) name = info ? std::string(info->test_suite_name()) + "." + info->name() : "global";
        for (char& c : name)
            if (c == '/') c = '_';
        path = fs::temp_directory_path() / ("medialoop-test-" + std::to_string(::getpid()) + "-" + name);
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() { fs::remove_all(path); }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    std::string str(const std::string& name) const { return (path / name).string(); }
    // CLI option that keeps the medial-axis cache inside this folder.
    std::string cache() const { return " --cache-dir " + (path / "cache").string(); }
};

}  // namespace mltest
