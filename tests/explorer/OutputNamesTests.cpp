// P, Export OBJ and Save camera write numbered files (OutputNames.h): absolute paths, and
// the next number when a file of that name exists, so nothing is overwritten silently.
#include "OutputNames.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace {
fs::path freshDir(const std::string& name) {
    const fs::path d = fs::path(SCREENSHOT_OUT_DIR) / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}
void touch(const fs::path& p) { std::ofstream(p) << "x"; }
}  // namespace

TEST(OutputNames, ScreenshotsAreNumberedAndNeverOverwritten) {
    const fs::path d = freshDir("names-png");
    const std::string first = explorer::numberedPath(d.string(), "medialoop-screenshot", ".png");
    EXPECT_EQ(first, (d / "medialoop-screenshot-001.png").string());
    EXPECT_TRUE(fs::path(first).is_absolute());
    touch(first);
    EXPECT_EQ(explorer::numberedPath(d.string(), "medialoop-screenshot", ".png"),
              (d / "medialoop-screenshot-002.png").string());
    touch(d / "medialoop-screenshot-003.png");
    EXPECT_EQ(explorer::numberedPath(d.string(), "medialoop-screenshot", ".png"),
              (d / "medialoop-screenshot-002.png").string())
        << "the smallest free number";
}

TEST(OutputNames, ARelativeFolderGivesAnAbsolutePath) {
    const fs::path d = freshDir("names-rel");
    const fs::path cwd = fs::current_path();
    fs::current_path(d);
    const std::string p = explorer::numberedPath(".", "medialoop-camera", ".json");
    fs::current_path(cwd);
    EXPECT_EQ(p, (fs::canonical(d) / "medialoop-camera-001.json").string());
}

TEST(OutputNames, AnExportPrefixIsFreeForEveryFileOfTheSet) {
    const fs::path d = freshDir("names-obj");
    EXPECT_EQ(explorer::numberedPrefix(d.string(), "medialoop-export"), (d / "medialoop-export-001").string());
    touch(d / "medialoop-export-001-inner-ma.obj");
    touch(d / "medialoop-export-002.obj");
    touch(d / "medialoop-export-0x.obj");  // not a number of ours
    EXPECT_EQ(explorer::numberedPrefix(d.string(), "medialoop-export"), (d / "medialoop-export-003").string());
}
