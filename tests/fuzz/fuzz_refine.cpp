// libFuzzer target: the lfs refinement's cache reader (loadCachedRefinement). Each input is
// tried as a whole entry, and with the magic and key put in front and the checksum appended
// (FNV-1a 64 over everything before it, CacheFile.h), so that the decoder sees arbitrary
// payloads. A hit must be a refinement of the base soups with indices in range and finite
// radii; a miss (nullopt) and InputError are the expected outcomes of a bad entry.
#include "FuzzSupport.h"
#include "medialoop/medial/LfsRefinementCache.h"

#include <cmath>
#include <cstring>
#include <vector>

namespace {

std::uint64_t fnv1a(const unsigned char* p, std::size_t n) {
    std::uint64_t h = 1469598103934665603ull;
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
    return h;
}

// The key's hash as the reader computes it: FNV-1a over the magic, the spheres' key hash, the
// target and the rounds (LfsRefinementCache.cpp).
std::uint64_t entryKey(const medialoop::MedialAxisKey& key, const medialoop::LfsRefinementOptions& o) {
    std::vector<unsigned char> b(8 + 8 + 8 + 4);
    const std::uint64_t k = key.hash();
    const std::int32_t rounds = o.maxRounds;
    std::memcpy(b.data(), "MLREFN01", 8);
    std::memcpy(b.data() + 8, &k, 8);
    std::memcpy(b.data() + 16, &o.target, 8);
    std::memcpy(b.data() + 24, &rounds, 4);
    return fnv1a(b.data(), b.size());
}

bool soupIsSound(const medialoop::MedialSoup& s, const medialoop::MedialSoup& base) {
    if (s.points.size() != s.radii.size() || s.points.size() < base.points.size()) return false;
    for (const auto& t : s.triangles)
        for (int i : t)
            if (i < 0 || std::size_t(i) >= s.points.size()) return false;
    for (double r : s.radii)
        if (!std::isfinite(r) || r < 0) return false;
    return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    medialoop::MedialAxisKey key;
    key.meshHash = 0x6d656469616c6f6full;
    key.level = 4;
    medialoop::LfsRefinementOptions options;
    medialoop::MedialAxis base;  // one point per side: the entry must start with it
    base.inner.points = {medialoop::Vec3(0, 0, 0)}, base.inner.radii = {0.5};
    base.outer.points = {medialoop::Vec3(1, 0, 0)}, base.outer.radii = {2.0};
    const std::string& dir = fuzz::scratchDir();
    const std::string path = medialoop::refinementEntryPath(dir, key, options);
    auto tryEntry = [&](const std::vector<unsigned char>& bytes) {
        fuzz::writeFile(path, bytes.data(), bytes.size());
        fuzz::expectOnlyInputErrors("loadCachedRefinement", [&] {
            const auto r = medialoop::loadCachedRefinement(dir, key, options, base, 3, 1.0);
            if (r && (!soupIsSound(r->axis.inner, base.inner) || !soupIsSound(r->axis.outer, base.outer) ||
                      r->refinement.patchLevel.size() != 3 || !(r->refinement.eta >= 0))) {
                std::fprintf(stderr, "fuzz finding: an unsound refinement entry was accepted\n");
                std::abort();
            }
        });
    };
    std::vector<unsigned char> bytes(data, data + size);
    tryEntry(bytes);
    std::vector<unsigned char> patched(16);
    const std::uint64_t k = entryKey(key, options);
    std::memcpy(patched.data(), "MLREFN01", 8);
    std::memcpy(patched.data() + 8, &k, 8);
    patched.insert(patched.end(), data, data + size);
    const std::uint64_t sum = fnv1a(patched.data(), patched.size());
    const auto* c = reinterpret_cast<const unsigned char*>(&sum);
    patched.insert(patched.end(), c, c + 8);
    tryEntry(patched);
    return 0;
}
