#pragma once
// On-disk cache of medial spheres, keyed by the control mesh's content and every parameter
// that changes them. Entries carry a checksum: a stale, truncated or corrupt file is a miss.
#include "medialoop/medial/MedialSpheres.h"
#include "medialoop/surface/Tessellation.h"

#include <optional>
#include <string>

namespace medialoop {

struct MedialAxisKey {
    std::uint64_t meshHash = 0;
    int level = 0, startLevel = 0, tolExp = 0, approxLevelSmooth = 0;
    RadiusSearch search = RadiusSearch::ShrinkingBall;
    LimitSurface::Evaluator evaluator = LimitSurface::Evaluator::Bfr;
    int singularRings = 0;  // foot points graded toward singular EVs (SingularGrading.h)
    int method = 0;         // pipeline's MedialMethod (only the smooth one, 0, is cached today)
    double nearFocalAccuracy = 1e-3;  // MedialSphereOptions::nearFocalAccuracy
    std::uint64_t hash() const;
};

std::uint64_t hashMesh(const TriMesh& mesh);

// $MEDIALOOP_CACHE_DIR, else $XDG_CACHE_HOME/medialoop, else ~/.cache/medialoop.
std::string defaultCacheDir();

std::string cacheEntryPath(const std::string& dir, const MedialAxisKey& key);

// Nullopt on a miss (absent, wrong size, wrong key, bad checksum).
std::optional<MedialSpheres> loadCachedSpheres(const std::string& dir, const MedialAxisKey& key,
                                               std::size_t expectedFootPoints);
// Whether SPHERES can be medial spheres of FOOT on SURFACE: finite values, radii within
// [0, kUnboundedRadiusFactor D], each foot point on its sphere, touch points in their patches.
// A cache entry is a file anyone who can write the cache folder may change, with a checksum
// recomputed: a checksum proves no more than that the file is whole (NaN centres reached GMP
// inside a CGAL query as SIGFPE). An implausible entry is a miss.
bool plausibleSpheres(const MedialSpheres& spheres, const Tessellation& foot, const LimitSurface& surface);

void storeCachedSpheres(const std::string& dir, const MedialAxisKey& key, const MedialSpheres& spheres);

}  // namespace medialoop
