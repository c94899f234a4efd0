#include "medialoop/base/AtomicFile.h"
#include "medialoop/base/Errors.h"

#include <signal.h>
#include <unistd.h>

#include <cctype>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace medialoop {
namespace fs = std::filesystem;

std::string temporaryPathFor(const std::string& path) {
    // The process id in the name: two processes writing the same file (batch runs sharing
    // one cache folder) each fill their own temporary, and the last rename wins whole.
    const fs::path p(path);
    return (p.parent_path() / ("." + p.filename().string() + ".tmp" + writerTag(::getpid()) + p.extension().string()))
        .string();
}

std::string writerTag(long pid) {
    static const std::string host = [] {
        char name[256] = {};
        if (::gethostname(name, sizeof name - 1) != 0) return std::string("host");
        std::string h(name);
        for (char& c : h)
            if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-') c = '-';
        return h.substr(0, 32);
    }();
    return std::to_string(pid) + "@" + host;
}

long writerProcessOf(const std::string& name) {
    // ".<file>.tmp<tag>[.<ext>]" or ".medialoop-tmp-<tag>+XXXXXX"
    static const std::string staging = ".medialoop-tmp-";
    std::size_t at = std::string::npos;
    if (name.rfind(staging, 0) == 0) at = staging.size();
    else if (!name.empty() && name[0] == '.' && name.rfind(".tmp") != std::string::npos) at = name.rfind(".tmp") + 4;
    if (at == std::string::npos) return 0;
    long pid = 0;
    std::size_t i = at;
    for (; i < name.size() && std::isdigit(static_cast<unsigned char>(name[i])) && pid < 1L << 40; ++i) pid = 10 * pid + (name[i] - '0');
    if (i == at) return 0;
    // The whole tag, up to its end ('+' before a staging folder's suffix, '.' or the end after a
    // temporary's: neither can be in a host name): another machine's is never ours to judge.
    const std::string tag = writerTag(pid);
    const std::size_t end = at + tag.size();
    const bool ends = end == name.size() || name[end] == '+' || name[end] == '.';
    return name.compare(at, tag.size(), tag) == 0 && ends ? pid : 0;
}

void removeStaleTemporaries(const std::string& dir) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        const long pid = writerProcessOf(e.path().filename().string());
        if (pid <= 0 || pid == long(::getpid())) continue;
        if (::kill(pid_t(pid), 0) == 0 || errno != ESRCH) continue;  // running (or not ours to ask)
        std::error_code ignored;
        fs::remove_all(e.path(), ignored);
    }
}

namespace {
// Why the last write failed, from errno (", No space left on device"), if it says. A file in a
// staging folder is named by its own name: the folder is gone when the message is read.
std::string writeFailure(const std::string& path, int err) {
    const fs::path p(path);
    const bool staged = p.parent_path().filename().string().rfind(".medialoop-tmp-", 0) == 0;
    return "cannot write " + (staged ? "output file " + p.filename().string() : path) +
           (err ? std::string(": ") + std::strerror(err) : std::string());
}

bool writeBytes(const std::string& tmp, const std::string& text) {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.close();  // a full disk often shows only when the last buffer goes out
    return !out.fail();
}
}  // namespace

void writeFileAtomically(const std::string& path, const std::function<bool(const std::string& tmp)>& write) {
    const std::string tmp = temporaryPathFor(path);
    std::error_code ec;
    errno = 0;
    if (!write(tmp)) {
        const int err = errno;
        fs::remove(tmp, ec);
        throw InputError(writeFailure(path, err));
    }
    fs::rename(tmp, path, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw InputError("cannot write " + path + ": " + ec.message());
    }
}

void writeTextFile(const std::string& path, const std::string& text) {
    writeFileAtomically(path, [&](const std::string& tmp) { return writeBytes(tmp, text); });
}

void writeTextFiles(const std::vector<std::pair<std::string, std::string>>& pathAndText) {
    std::vector<std::string> temporaries;
    std::error_code ec;
    auto removeAll = [&] {
        for (const std::string& t : temporaries) fs::remove(t, ec);
    };
    for (const auto& [path, text] : pathAndText) {
        temporaries.push_back(temporaryPathFor(path));
        errno = 0;
        if (!writeBytes(temporaries.back(), text)) {
            const int err = errno;
            removeAll();
            throw InputError(writeFailure(path, err));
        }
    }
    for (std::size_t i = 0; i < pathAndText.size(); ++i) {
        fs::rename(temporaries[i], pathAndText[i].first, ec);
        if (ec) {
            const std::string why = ec.message();
            for (std::size_t j = i; j < temporaries.size(); ++j) fs::remove(temporaries[j], ec);
            throw InputError("cannot write " + pathAndText[i].first + ": " + why);
        }
    }
}

}  // namespace medialoop
