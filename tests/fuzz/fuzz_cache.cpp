// libFuzzer target: the medial-axis cache reader (loadCachedSpheres). The input is written as
// the cache entry of a fixed key. A random file almost never passes the entry's checksum, so
// each input is tried twice: as it is, and with the header's key and count and the trailing
// checksum patched to match (FNV-1a 64 over everything before it, the documented entry
// format of MedialAxisCache.cpp), so that the record decoder sees arbitrary payloads too.
// A miss (nullopt) and InputError are the expected outcomes of a bad entry.
#include "FuzzSupport.h"
#include "medialoop/medial/MedialAxisCache.h"

#include <cstring>
#include <vector>

namespace {

constexpr std::size_t kHeaderBytes = 8 + 8 + 8 + 8;       // magic, key, count, tau
constexpr std::size_t kRecordBytes = 9 * 8 + 3 * 4 + 1;   // one sphere

std::uint64_t fnv1a(const unsigned char* p, std::size_t n) {
    std::uint64_t h = 1469598103934665603ull;
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
    return h;
}

void tryEntry(const std::string& dir, const medialoop::MedialAxisKey& key, const std::vector<unsigned char>& bytes,
              std::size_t expected) {
    fuzz::writeFile(medialoop::cacheEntryPath(dir, key), bytes.data(), bytes.size());
    fuzz::expectOnlyInputErrors("loadCachedSpheres", [&] {
        const auto s = medialoop::loadCachedSpheres(dir, key, expected);
        if (s && (s->inner.size() != expected || s->outer.size() != expected)) {
            std::fprintf(stderr, "fuzz finding: cache hit with %zu/%zu spheres, expected %zu\n", s->inner.size(),
                         s->outer.size(), expected);
            std::abort();
        }
    });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    medialoop::MedialAxisKey key;
    key.meshHash = 0x6d656469616c6f6full;
    key.level = 4;
    key.startLevel = 8;
    key.tolExp = 6;
    const std::string& dir = fuzz::scratchDir();
    // The foot-point count the caller would expect for an entry of this size (the reader
    // must reject every other count and size itself).
    const std::size_t expected = size > kHeaderBytes + 8 ? (size - kHeaderBytes - 8) / (2 * kRecordBytes) : 0;

    std::vector<unsigned char> bytes(data, data + size);
    tryEntry(dir, key, bytes, expected);
    tryEntry(dir, key, bytes, expected + 1);

    if (size >= kHeaderBytes + 8) {
        const std::uint64_t k = key.hash(), n = expected;
        bytes.resize(kHeaderBytes + 2 * n * kRecordBytes + 8);
        std::memcpy(bytes.data(), "MLAXIS05", 8);  // MedialAxisCache.cpp kMagic
        std::memcpy(bytes.data() + 8, &k, 8);
        std::memcpy(bytes.data() + 16, &n, 8);
        const std::uint64_t sum = fnv1a(bytes.data(), bytes.size() - 8);
        std::memcpy(bytes.data() + bytes.size() - 8, &sum, 8);
        tryEntry(dir, key, bytes, expected);
    }
    return 0;
}
