#include "medialoop/base/OutputFolder.h"
#include "medialoop/base/AtomicFile.h"
#include "medialoop/base/Errors.h"

#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>

namespace medialoop {
namespace fs = std::filesystem;

static const std::string kStagingPrefix = ".medialoop-tmp-";

bool isStagingFolderName(const std::string& name) { return name.rfind(kStagingPrefix, 0) == 0; }

StagedOutputFolder::StagedOutputFolder(const std::string& target) : target_(target) {
    if (target.empty()) throw InputError("output folder is empty: give a path");
    std::error_code ec;
    const fs::path t = fs::absolute(target, ec);
    if (fs::exists(t, ec) && !fs::is_directory(t, ec)) throw InputError("output folder is a file: " + target);
    targetIsNew_ = !fs::exists(t, ec);
    const fs::path home = targetIsNew_ ? t.parent_path() : t;
    fs::create_directories(home, ec);
    if (ec) throw InputError("cannot create output folder " + target + ": " + ec.message());
    removeStaleTemporaries(home.string());  // what a killed run left here
    std::string pattern = (home / (kStagingPrefix + writerTag(::getpid()) + "+XXXXXX")).string();
    if (!::mkdtemp(pattern.data()))
        throw InputError("cannot write output folder " + target + ": no staging folder in " + home.string());
    staging_ = pattern;
    // mkdtemp makes it 0700; a new output folder gets the permissions mkdir would give it.
    const mode_t mask = ::umask(0);
    ::umask(mask);
    fs::permissions(staging_, fs::perms(0777 & ~mask), ec);
}

StagedOutputFolder::~StagedOutputFolder() {
    std::error_code ec;
    if (!staging_.empty()) fs::remove_all(staging_, ec);
}

std::string StagedOutputFolder::path(const std::string& name) const { return (fs::path(staging_) / name).string(); }

void StagedOutputFolder::publish() {
    if (published_) return;
    std::error_code ec;
    if (targetIsNew_) {
        // One rename: the folder appears with every file in it. If TARGET appeared meanwhile,
        // fall back to moving the files.
        fs::rename(staging_, target_, ec);
        if (!ec) {
            staging_.clear();
            published_ = true;
            return;
        }
    }
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(staging_, ec)) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
        fs::rename(f, fs::path(target_) / f.filename(), ec);
        if (ec) throw InputError("cannot write " + (fs::path(target_) / f.filename()).string() + ": " + ec.message());
    }
    fs::remove(staging_, ec);  // empty now
    staging_.clear();
    published_ = true;
}

}  // namespace medialoop
