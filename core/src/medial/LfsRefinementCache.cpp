#include "medialoop/medial/LfsRefinementCache.h"
#include "medial/CacheFile.h"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

namespace medialoop {
namespace {

constexpr char kMagic[8] = {'M', 'L', 'R', 'E', 'F', 'N', '0', '1'};

// Refinements of 1e8 added points are far beyond any size guard; an entry claiming more is foreign.
constexpr std::uint64_t kMaxEntryBytes = std::uint64_t(1) << 34;

std::uint64_t entryKey(const MedialAxisKey& key, const LfsRefinementOptions& o) {
    cache::Fnv1a f;
    f.add(kMagic, sizeof kMagic);
    f.add(key.hash());
    f.add(o.target);
    f.add(std::int32_t(o.maxRounds));
    return f.h;
}

void putSoup(cache::ByteWriter& w, const MedialSoup& s) {
    w.put(std::uint64_t(s.points.size()));
    w.put(std::uint64_t(s.triangles.size()));
    w.put(std::int64_t(s.droppedTriangles));
    for (const Vec3& p : s.points) w.put(p.x()), w.put(p.y()), w.put(p.z());
    for (double r : s.radii) w.put(r);
    for (const Tri& t : s.triangles) w.put(std::int32_t(t[0])), w.put(std::int32_t(t[1])), w.put(std::int32_t(t[2]));
}

// The soup, if the entry holds a whole one that extends BASE with finite values.
bool getSoup(cache::ByteReader& r, const MedialSoup& base, double rMax, MedialSoup& s) {
    const auto n = r.get<std::uint64_t>(), t = r.get<std::uint64_t>();
    const auto dropped = r.get<std::int64_t>();
    if (!r.ok() || n < base.points.size() || t < base.triangles.size() || !r.fits(n, 32) || !r.fits(t, 12)) return false;
    if (dropped < 0 || dropped > std::int64_t(1) << 40) return false;
    s.droppedTriangles = int(dropped);
    s.points.resize(n);
    s.radii.resize(n);
    s.triangles.resize(t);
    for (Vec3& p : s.points) {
        const double x = r.get<double>(), y = r.get<double>(), z = r.get<double>();
        p = Vec3(x, y, z);
        if (!p.allFinite()) return false;
    }
    for (double& x : s.radii) {
        x = r.get<double>();
        if (!(x >= 0 && x <= rMax)) return false;
    }
    for (Tri& tri : s.triangles)
        for (int& i : tri) {
            i = r.get<std::int32_t>();
            if (i < 0 || std::uint64_t(i) >= n) return false;
        }
    if (!r.ok()) return false;
    for (std::size_t i = 0; i < base.points.size(); ++i)
        if (s.points[i] != base.points[i] || s.radii[i] != base.radii[i]) return false;
    for (std::size_t i = 0; i < base.triangles.size(); ++i)
        if (s.triangles[i] != base.triangles[i]) return false;
    return true;
}

}  // namespace

std::string refinementEntryPath(const std::string& dir, const MedialAxisKey& key, const LfsRefinementOptions& options) {
    std::ostringstream name;
    name << "refine-" << std::hex << std::setw(16) << std::setfill('0') << entryKey(key, options) << ".bin";
    return (std::filesystem::path(dir) / name.str()).string();
}

std::optional<RefinedAxis> loadCachedRefinement(const std::string& dir, const MedialAxisKey& key,
                                                const LfsRefinementOptions& options, const MedialAxis& base,
                                                int patches, double diameter) {
    const auto entry = cache::readEntry(refinementEntryPath(dir, key, options), kMaxEntryBytes);
    if (!entry) return std::nullopt;
    cache::ByteReader r(*entry);
    char magic[sizeof kMagic];
    for (char& c : magic) c = r.get<char>();
    if (std::memcmp(magic, kMagic, sizeof kMagic) != 0 || r.get<std::uint64_t>() != entryKey(key, options))
        return std::nullopt;
    RefinedAxis out;
    const double rMax = kUnboundedRadiusFactor * diameter * (1 + 1e-9);
    if (!getSoup(r, base.inner, rMax, out.axis.inner) || !getSoup(r, base.outer, rMax, out.axis.outer)) return std::nullopt;
    LfsRefinement& f = out.refinement;
    f.eta = r.get<double>();
    f.etaBefore = r.get<double>();
    f.addedFootPoints = r.get<std::int64_t>();
    f.rounds = r.get<std::int32_t>();
    f.pointsEstimated = r.get<std::int64_t>();
    const auto k = r.get<std::uint64_t>();
    if (!r.ok() || k != std::uint64_t(patches) || !r.fits(k, 12)) return std::nullopt;
    f.patchLevel.resize(k);
    f.patchEta.resize(k);
    for (int& l : f.patchLevel) l = r.get<std::int32_t>();
    for (double& e : f.patchEta) e = r.get<double>();
    if (!r.atEnd()) return std::nullopt;
    // The estimate's values and counts mean what they say, or the entry is foreign.
    const std::size_t added = out.axis.inner.points.size() - base.inner.points.size();
    if (!(f.eta >= 0 && f.eta < 1e6 && f.etaBefore >= 0 && f.etaBefore < 1e6) || f.rounds < 0 ||
        f.rounds > options.maxRounds || f.addedFootPoints != std::int64_t(added) ||
        out.axis.outer.points.size() - base.outer.points.size() != added || f.pointsEstimated < 0)
        return std::nullopt;
    for (std::size_t i = 0; i < k; ++i)
        if (f.patchLevel[i] < 1 || f.patchLevel[i] > (1 << 20) || !(f.patchEta[i] >= 0 && f.patchEta[i] <= f.eta))
            return std::nullopt;
    return out;
}

void storeCachedRefinement(const std::string& dir, const MedialAxisKey& key, const LfsRefinementOptions& options,
                           const RefinedAxis& refined) {
    cache::ByteWriter w;
    w.put(kMagic, sizeof kMagic);
    w.put(entryKey(key, options));
    putSoup(w, refined.axis.inner);
    putSoup(w, refined.axis.outer);
    const LfsRefinement& f = refined.refinement;
    w.put(f.eta);
    w.put(f.etaBefore);
    w.put(std::int64_t(f.addedFootPoints));
    w.put(std::int32_t(f.rounds));
    w.put(std::int64_t(f.pointsEstimated));
    w.put(std::uint64_t(f.patchLevel.size()));
    for (int l : f.patchLevel) w.put(std::int32_t(l));
    for (double e : f.patchEta) w.put(e);
    cache::writeEntry(refinementEntryPath(dir, key, options), std::move(w.bytes()));
}

}  // namespace medialoop
