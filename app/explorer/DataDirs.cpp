#include "DataDirs.h"

#include <filesystem>

namespace explorer {

namespace fs = std::filesystem;

std::string dataDir(const std::string& subdir, const std::string& probeFile, const std::string& fallback) {
    std::error_code ec;
    // Linux: the running binary, whatever the current directory or argv[0] was.
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const fs::path installed = exe.parent_path().parent_path() / "share" / "medialoop" / subdir;
        if (fs::is_regular_file(installed / probeFile, ec)) return installed.string();
    }
    return fallback;
}

}  // namespace explorer
