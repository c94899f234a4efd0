#pragma once
// On-disk cache of the lfs refinement (LfsRefinement.h) beside the sphere cache: the refined
// MA soups and the estimate, keyed by the spheres' key and the refinement's options. A cached
// run then skips the refinement's spheres and distance queries as it skips the uniform ones.
#include "medialoop/medial/LfsRefinement.h"
#include "medialoop/medial/MedialAxisCache.h"

#include <optional>
#include <string>

namespace medialoop {

struct RefinedAxis {
    MedialAxis axis;          // the base soups with the refinement's points and triangles appended
    LfsRefinement refinement;
};

std::string refinementEntryPath(const std::string& dir, const MedialAxisKey& key, const LfsRefinementOptions& options);

// Nullopt on a miss, and for an entry that is not a refinement of BASE on a surface of
// PATCHES patches and diameter D: the refined soups must begin with BASE's points, radii and
// triangles, index only their own points, and hold finite radii in [0, kUnboundedRadiusFactor D].
std::optional<RefinedAxis> loadCachedRefinement(const std::string& dir, const MedialAxisKey& key,
                                                const LfsRefinementOptions& options, const MedialAxis& base,
                                                int patches, double diameter);

void storeCachedRefinement(const std::string& dir, const MedialAxisKey& key, const LfsRefinementOptions& options,
                           const RefinedAxis& refined);

}  // namespace medialoop
