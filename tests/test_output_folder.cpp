// base/OutputFolder.h: a command's files appear in the target folder all together or not at
// all; an unpublished staging folder leaves no trace; a new target gets normal permissions.
#include "support/TestFiles.h"

#include "medialoop/base/AtomicFile.h"
#include "medialoop/base/Errors.h"
#include "medialoop/base/OutputFolder.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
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


// Issue 22: the explorer's screenshot and slice SVG, and its batch PNGs, are written through
// these: a folder that cannot be written and a full disk are errors naming the reason, and a
// failure of one file leaves none of the set behind.
TEST(AtomicFiles, SeveralFilesAppearAllOrNone) {
    TempDir t;
    const std::string png = (t.path / "out.png").string(), svg = (t.path / "missing-folder" / "slice.svg").string();
    try {
        writeTextFiles({{png, "png bytes"}, {svg, "<svg/>"}});
        ADD_FAILURE() << "a file in a missing folder was written";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("slice.svg: No such file or directory"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(listing(t.path).empty()) << "the first file (or a temporary) was left behind";
    writeTextFiles({{png, "png bytes"}, {(t.path / "slice.svg").string(), "<svg/>"}});
    EXPECT_EQ(listing(t.path), (std::set<std::string>{"out.png", "slice.svg"}));
    EXPECT_EQ(slurp(t.path / "out.png"), "png bytes");
}

TEST(AtomicFiles, AFullDiskIsAnErrorAndLeavesNoFile) {
    TempDir t;
    const fs::path small = t.path / "small";
    fs::create_directories(small);
    if (std::system(("mount -t tmpfs -o size=64k tmpfs " + small.string() + " 2>/dev/null").c_str()) != 0)
        GTEST_SKIP() << "cannot mount a small tmpfs here (needs root)";
    const std::string big(1 << 20, 'x');
    std::string message;
    try {
        writeTextFile((small / "big.png").string(), big);
    } catch (const InputError& e) {
        message = e.what();
    }
    const std::set<std::string> left = listing(small);
    std::system(("umount " + small.string()).c_str());
    EXPECT_NE(message.find("big.png: No space left on device"), std::string::npos) << message;
    EXPECT_TRUE(left.empty()) << *left.begin();
}

// Issue 22: staging folders and cache temporaries left by SIGKILL were never cleaned; the next
// run in the folder removes those whose process is gone and leaves a running one's alone.
TEST(AtomicFiles, ARunRemovesWhatAKilledRunLeft) {
    TempDir t;
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    int status = 0;
    ::waitpid(child, &status, 0);  // now a process id that runs nothing
    const std::string dead = writerTag(child), live = writerTag(1);  // init runs
    const std::string otherMachine = std::to_string(child) + "@another-host";
    fs::create_directories(t.path / (".medialoop-tmp-" + dead + "+abc123"));
    writeTextFile((t.path / (".medialoop-tmp-" + dead + "+abc123") / "summary.json").string(), "{}");
    std::ofstream(t.path / (".entry.mlax.tmp" + dead + ".mlax")) << "partial";
    fs::create_directories(t.path / (".medialoop-tmp-" + live + "+def456"));
    std::ofstream(t.path / (".entry.mlax.tmp" + live + ".mlax")) << "being written";
    // The same process id on another machine sharing the folder: not ours to judge.
    fs::create_directories(t.path / (".medialoop-tmp-" + otherMachine + "+ghi789"));
    EXPECT_EQ(writerProcessOf(".medialoop-tmp-" + dead + "+abc123"), long(child));
    EXPECT_EQ(writerProcessOf(".x.tmp" + dead + ".png"), long(child));
    EXPECT_EQ(writerProcessOf(".medialoop-tmp-" + otherMachine + "+ghi789"), 0);
    EXPECT_EQ(writerProcessOf("summary.json"), 0);
    EXPECT_EQ(writerProcessOf(".x.tmp" + dead + "x.png"), 0) << "a longer host name is another host";
    {
        StagedOutputFolder staged(t.path.string());
        writeTextFile(staged.path("a.txt"), "a");
        staged.publish();
    }
    EXPECT_EQ(listing(t.path), (std::set<std::string>{"a.txt", ".medialoop-tmp-" + live + "+def456", ".entry.mlax.tmp" + live + ".mlax",
                                                       ".medialoop-tmp-" + otherMachine + "+ghi789"}));
}

}  // namespace
