#include "medial/CacheFile.h"
#include "medialoop/base/AtomicFile.h"
#include "medialoop/base/Errors.h"

#include <filesystem>
#include <fstream>
#include <iterator>

namespace medialoop::cache {
namespace fs = std::filesystem;

void writeEntry(const std::string& path, std::vector<unsigned char> bytes) {
    Fnv1a f;
    f.add(bytes.data(), bytes.size());
    const auto* c = reinterpret_cast<const unsigned char*>(&f.h);
    bytes.insert(bytes.end(), c, c + sizeof f.h);
    std::error_code ec;
    const fs::path dir = fs::path(path).parent_path();
    fs::create_directories(dir, ec);
    removeStaleTemporaries(dir.string());  // entries a killed run was writing
    try {
        writeFileAtomically(path, [&](const std::string& tmp) {
            std::ofstream out(tmp, std::ios::binary);
            out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
            return bool(out.flush());
        });
    } catch (const InputError&) {
    }
}

std::optional<std::vector<unsigned char>> readEntry(const std::string& path, std::uint64_t maxBytes) {
    // Only a regular file: opening a FIFO put there would block for ever, a device never end.
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) return std::nullopt;
    const std::uintmax_t size = fs::file_size(path, ec);
    if (ec || size < 8 || size > maxBytes) return std::nullopt;
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.size() != size) return std::nullopt;
    std::uint64_t stored;
    std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
    bytes.resize(bytes.size() - 8);
    Fnv1a f;
    f.add(bytes.data(), bytes.size());
    if (f.h != stored) return std::nullopt;
    return bytes;
}

}  // namespace medialoop::cache
