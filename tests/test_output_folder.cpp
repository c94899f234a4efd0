// base/OutputFolder.h: a command's files appear in the target folder all together or not at
// all; an unpublished staging folder leaves no trace; a new target gets normal permissions.
#include "support/TestFiles.h"

#include "medialoop/base/AtomicFile.h"
#include "medialoop/base/Errors.h"
#include "medialoop/base/OutputFolder.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <set>

using namespace medialoop;
using namespace mltest;

namespace {

std::set<std::string> listing(const fs::path& dir) {
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
    return names;
}

TEST(StagedOutputFolder, UnpublishedLeavesAnExistingTargetAsItWas) {
    TempDir t;
    const fs::path out = t.path / "out";
    fs::create_directories(out);
    writeTextFile((out / "keep.txt").string(), "old");
    writeTextFile((out / "summary.json").string(), "old summary");
    {
        StagedOutputFolder staged(out.string());
        EXPECT_EQ(fs::path(staged.staging()).parent_path(), out);  // same file system: renames
        EXPECT_TRUE(isStagingFolderName(fs::path(staged.staging()).filename().string()));
        writeTextFile(staged.path("summary.json"), "new summary");
        writeTextFile(staged.path("a.csv"), "a");
        EXPECT_FALSE(fs::exists(out / "a.csv"));  // nothing visible before publish
    }  // an error or a signal: destroyed unpublished
    EXPECT_EQ(listing(out), (std::set<std::string>{"keep.txt", "summary.json"}));
    EXPECT_EQ(slurp(out / "summary.json"), "old summary");
}

TEST(StagedOutputFolder, PublishMovesEveryFileAndReplacesOldOnes) {
    TempDir t;
    const fs::path out = t.path / "out";
    fs::create_directories(out);
    writeTextFile((out / "keep.txt").string(), "old");
    writeTextFile((out / "summary.json").string(), "old summary");
    StagedOutputFolder staged(out.string());
    writeTextFile(staged.path("summary.json"), "new summary");
    writeTextFile(staged.path("a.csv"), "a");
    staged.publish();
    EXPECT_EQ(listing(out), (std::set<std::string>{"keep.txt", "summary.json", "a.csv"}));
    EXPECT_EQ(slurp(out / "summary.json"), "new summary");
}

TEST(StagedOutputFolder, ANewTargetAppearsWholeWithNormalPermissions) {
    TempDir t;
    const fs::path out = t.path / "new" / "deeper";
    {
        StagedOutputFolder unpublished(out.string());
        writeTextFile(unpublished.path("a.csv"), "a");
        EXPECT_FALSE(fs::exists(out));
    }
    EXPECT_FALSE(fs::exists(out));
    EXPECT_TRUE(listing(t.path / "new").empty());  // the staging folder went too
    StagedOutputFolder staged(out.string());
    EXPECT_EQ(fs::path(staged.staging()).parent_path(), out.parent_path());
    writeTextFile(staged.path("a.csv"), "a");
    writeTextFile(staged.path("b.csv"), "b");
    EXPECT_FALSE(fs::exists(out));
    staged.publish();
    EXPECT_EQ(listing(out), (std::set<std::string>{"a.csv", "b.csv"}));
    EXPECT_EQ(listing(t.path / "new"), (std::set<std::string>{"deeper"}));
    const mode_t mask = ::umask(0);
    ::umask(mask);
    struct stat st {};
    ASSERT_EQ(::stat(out.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0777 & ~mask);  // not mkdtemp's 0700
}

TEST(StagedOutputFolder, ATargetThatIsAFileIsAnInputError) {
    TempDir t;
    writeTextFile((t.path / "f").string(), "x");
    EXPECT_THROW(StagedOutputFolder((t.path / "f").string()), InputError);
    EXPECT_THROW(StagedOutputFolder(""), InputError);
}

}  // namespace
