#pragma once
// A command's output files as one set: they are written into a staging folder on the same
// file system as the target and moved into place only by publish(), so the target folder has
// either all of the new files or none of them (an error, a cancel or a crash before publish
// leaves it untouched). An unpublished staging folder is removed with the object.
//
//   OUT exists:   staging OUT/.medialoop-tmp-PID@HOST+XXXXXX, publish renames each file into OUT;
//   OUT is new:   staging PARENT/.medialoop-tmp-PID@HOST+XXXXXX, publish renames the folder to OUT.
// A staging folder whose process is gone (SIGKILL) is removed by the next run there on HOST.
#include <string>
#include <vector>

namespace medialoop {

class StagedOutputFolder {
public:
    // Creates the staging folder (and TARGET's missing ancestors, not TARGET itself); throws
    // InputError if TARGET is a file or the staging folder cannot be created.
    explicit StagedOutputFolder(const std::string& target);
    ~StagedOutputFolder();  // removes the staging folder unless published
    StagedOutputFolder(const StagedOutputFolder&) = delete;
    StagedOutputFolder& operator=(const StagedOutputFolder&) = delete;

    // Where to write the output file NAME (a plain file name) until publish().
    std::string path(const std::string& name) const;
    // Moves every staged file into the target; throws InputError if a rename fails (the files
    // already moved stay, the rest are removed with the staging folder).
    void publish();

    const std::string& target() const { return target_; }
    const std::string& staging() const { return staging_; }

private:
    std::string target_, staging_;
    bool targetIsNew_ = false;
    bool published_ = false;
};

// True for the names staging folders get, so that listings and tests can tell them apart.
bool isStagingFolderName(const std::string& name);

}  // namespace medialoop
