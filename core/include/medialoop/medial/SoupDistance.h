#pragma once
// Chamfer distance between two medial-axis soups (seed Table 5.2): N points sampled on each
// soup uniformly by area, the RMS of their distances to the other soup, both directions.
#include "medialoop/medial/MedialAxis.h"

#include <cstdint>

namespace medialoop {

struct ChamferDistance {
    double rmsAToB = 0, rmsBToA = 0;  // samples of A -> soup B, samples of B -> soup A
    std::size_t samplesA = 0, samplesB = 0;
};

// Samples by CGAL's seeded generator (same SEED, same points); triangles of zero area are not
// sampled. Throws InputError if a soup has no area.
ChamferDistance chamferDistance(const MedialSoup& a, const MedialSoup& b, std::size_t samples, std::uint32_t seed = 1,
                                const CancelToken* cancel = nullptr);

}  // namespace medialoop
