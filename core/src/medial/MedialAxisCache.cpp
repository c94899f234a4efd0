#include "medialoop/medial/MedialAxisCache.h"
#include "medialoop/base/AtomicFile.h"
#include "medialoop/base/Errors.h"
#include "medial/CacheFile.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace medialoop {
namespace fs = std::filesystem;
namespace {

// 03: spheres at singular extraordinary vertices carry SphereStatus::Singular. 05: radii near
// focal points to a relative accuracy (NearFootBound), on by default.
constexpr char kMagic[8] = {'M', 'L', 'A', 'X', 'I', 'S', '0', '5'};

using cache::Fnv1a;

// Field-by-field record so that padding never enters the file or the checksum.
constexpr std::size_t kRecordBytes = 9 * 8 + 3 * 4 + 1;

void pack(const MedialSphere& m, unsigned char* out) {
    const double d[9] = {m.centre.x(), m.centre.y(), m.centre.z(), m.radius, m.touchU, m.touchV,
                         m.touch.x(),  m.touch.y(),  m.touch.z()};
    const std::int32_t i[3] = {m.touchPatch, m.iterations, m.closestPointCalls};
    std::memcpy(out, d, sizeof d);
    std::memcpy(out + sizeof d, i, sizeof i);
    out[sizeof d + sizeof i] = std::uint8_t(m.status);
}

MedialSphere unpack(const unsigned char* in) {
    double d[9];
    std::int32_t i[3];
    std::memcpy(d, in, sizeof d);
    std::memcpy(i, in + sizeof d, sizeof i);
    MedialSphere m;
    m.centre = Vec3(d[0], d[1], d[2]);
    m.radius = d[3];
    m.touchU = d[4];
    m.touchV = d[5];
    m.touch = Vec3(d[6], d[7], d[8]);
    m.touchPatch = i[0];
    m.iterations = i[1];
    m.closestPointCalls = i[2];
    m.status = SphereStatus(in[sizeof d + sizeof i]);
    return m;
}

}  // namespace

std::uint64_t hashMesh(const TriMesh& mesh) {
    Fnv1a f;
    f.add(std::uint64_t(mesh.points.size()));
    for (const Vec3& p : mesh.points) f.add(p.data(), 3 * sizeof(double));
    f.add(std::uint64_t(mesh.faces.size()));
    for (const Tri& t : mesh.faces) f.add(t.data(), 3 * sizeof(int));
    return f.h;
}

std::uint64_t MedialAxisKey::hash() const {
    Fnv1a f;
    f.add(kMagic, sizeof kMagic);
    f.add(meshHash);
    const std::int32_t v[8] = {level, startLevel, tolExp, approxLevelSmooth, std::int32_t(search),
                               std::int32_t(evaluator), singularRings, method};
    f.add(v, sizeof v);
    f.add(&nearFocalAccuracy, sizeof nearFocalAccuracy);
    return f.h;
}

std::string defaultCacheDir() {
    if (const char* d = std::getenv("MEDIALOOP_CACHE_DIR"); d && *d) return d;
    if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return (fs::path(x) / "medialoop").string();
    if (const char* h = std::getenv("HOME"); h && *h) return (fs::path(h) / ".cache" / "medialoop").string();
    return (fs::temp_directory_path() / "medialoop-cache").string();
}

std::string cacheEntryPath(const std::string& dir, const MedialAxisKey& key) {
    std::ostringstream name;
    name << "axis-" << std::hex << std::setw(16) << std::setfill('0') << key.hash() << ".bin";
    return (fs::path(dir) / name.str()).string();
}

std::optional<MedialSpheres> loadCachedSpheres(const std::string& dir, const MedialAxisKey& key,
                                               std::size_t expectedFootPoints) {
    const std::size_t header = sizeof kMagic + 8 + 8 + 8;
    const std::size_t payload = 2 * expectedFootPoints * kRecordBytes;
    // The size is checked before the file is read: a wrong one is a miss at no cost.
    const auto entry = cache::readEntry(cacheEntryPath(dir, key), header + payload + 8);
    if (!entry || entry->size() != header + payload) return std::nullopt;
    const std::vector<unsigned char>& bytes = *entry;
    if (std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) return std::nullopt;
    std::uint64_t storedKey, n;
    double tau;
    std::memcpy(&storedKey, bytes.data() + 8, 8);
    std::memcpy(&n, bytes.data() + 16, 8);
    std::memcpy(&tau, bytes.data() + 24, 8);
    if (storedKey != key.hash() || n != expectedFootPoints) return std::nullopt;
    MedialSpheres s;
    s.tauMesh = tau;
    s.inner.resize(n);
    s.outer.resize(n);
    const unsigned char* p = bytes.data() + header;
    for (std::size_t i = 0; i < n; ++i, p += kRecordBytes) s.inner[i] = unpack(p);
    for (std::size_t i = 0; i < n; ++i, p += kRecordBytes) s.outer[i] = unpack(p);
    // A status this build does not know is a foreign entry, not a result.
    for (const auto* side : {&s.inner, &s.outer})
        for (const MedialSphere& m : *side)
            if (int(m.status) >= kSphereStatusCount) return std::nullopt;
    return s;
}

bool plausibleSpheres(const MedialSpheres& spheres, const Tessellation& foot, const LimitSurface& surface) {
    const std::size_t n = foot.vertices.size();
    if (spheres.inner.size() != n || spheres.outer.size() != n) return false;
    const double D = surface.diameter(), rMax = kUnboundedRadiusFactor * D * (1 + 1e-9);
    if (!(spheres.tauMesh > 0 && spheres.tauMesh < D)) return false;
    auto inUnit = [](double t) { return t >= -1e-9 && t <= 1 + 1e-9; };
    for (const auto* side : {&spheres.inner, &spheres.outer})
        for (std::size_t i = 0; i < n; ++i) {
            const MedialSphere& m = (*side)[i];
            if (int(m.status) >= kSphereStatusCount) return false;
            if (!(m.radius >= 0 && m.radius <= rMax) || !m.centre.allFinite() || !m.touch.allFinite()) return false;
            // The foot point is on its sphere (the sphere is tangent there).
            const double off = std::abs((m.centre - foot.vertices[i].geom.p).norm() - m.radius);
            if (!(off <= 1e-6 * D + 1e-9 * m.radius)) return false;
            if (m.touchPatch < -1 || m.touchPatch >= surface.numPatches()) return false;
            if (m.touchPatch >= 0 && !(inUnit(m.touchU) && inUnit(m.touchV) && m.touchU + m.touchV <= 1 + 1e-9))
                return false;
        }
    return true;
}

void storeCachedSpheres(const std::string& dir, const MedialAxisKey& key, const MedialSpheres& s) {
    const std::uint64_t k = key.hash(), n = s.inner.size();
    std::vector<unsigned char> bytes(sizeof kMagic + 24 + 2 * n * kRecordBytes);
    std::memcpy(bytes.data(), kMagic, sizeof kMagic);
    std::memcpy(bytes.data() + 8, &k, 8);
    std::memcpy(bytes.data() + 16, &n, 8);
    std::memcpy(bytes.data() + 24, &s.tauMesh, 8);
    unsigned char* p = bytes.data() + 32;
    for (const auto& m : s.inner) pack(m, p), p += kRecordBytes;
    for (const auto& m : s.outer) pack(m, p), p += kRecordBytes;
    cache::writeEntry(cacheEntryPath(dir, key), std::move(bytes));
}

}  // namespace medialoop
