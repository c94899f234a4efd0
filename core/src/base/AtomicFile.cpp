#include "medialoop/base/AtomicFile.h"
#include "medialoop/base/Errors.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace medialoop {
namespace fs = std::filesystem;

std::string temporaryPathFor(const std::string& path) {
    // The process id in the name: two processes writing the same file (batch runs sharing
    // one cache folder) each fill their own temporary, and the last rename wins whole.
    const fs::path p(path);
    return (p.parent_path() / ("." + p.filename().string() + ".tmp" + std::to_string(::getpid()) + p.extension().string()))
        .string();
}

void writeFileAtomically(const std::string& path, const std::function<bool(const std::string& tmp)>& write) {
    const std::string tmp = temporaryPathFor(path);
    std::error_code ec;
    if (!write(tmp)) {
        fs::remove(tmp, ec);
        throw InputError("cannot write " + path);
    }
    fs::rename(tmp, path, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw InputError("cannot write " + path + ": " + ec.message());
    }
}

void writeTextFile(const std::string& path, const std::string& text) {
    writeFileAtomically(path, [&](const std::string& tmp) {
        std::ofstream out(tmp, std::ios::binary);
        out << text;
        return bool(out.flush());
    });
}

}  // namespace medialoop
