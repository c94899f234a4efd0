#pragma once
// Chamfer distance between two medial-axis soups (seed Table 5.2): N points sampled on each
// soup uniformly by area, the RMS of their distances to the other soup, both directions.
#include "medialoop/medial/MedialAxis.h"

#include <cstdint>
#include <memory>

namespace medialoop {

struct ChamferDistance {
    double rmsAToB = 0, rmsBToA = 0;  // samples of A -> soup B, samples of B -> soup A
    std::size_t samplesA = 0, samplesB = 0;
};

// Samples by CGAL's seeded generator (same SEED, same points); triangles of zero area are not
// sampled. Throws InputError if a soup has no area.
ChamferDistance chamferDistance(const MedialSoup& a, const MedialSoup& b, std::size_t samples, std::uint32_t seed = 1,
                                const CancelToken* cancel = nullptr);

// One soup prepared once for many Chamfer distances against it (a study's reference): its
// triangles' tree and its own N area samples. distanceTo(A, SEED) equals
// chamferDistance(A, reference, N, SEED) when the reference was prepared with SEED + 1.
class ChamferReference {
public:
    ChamferReference(const MedialSoup& reference, std::size_t samples, std::uint32_t seed = 2,
                     const CancelToken* cancel = nullptr);
    ~ChamferReference();
    ChamferReference(const ChamferReference&) = delete;
    ChamferReference& operator=(const ChamferReference&) = delete;
    ChamferDistance distanceTo(const MedialSoup& a, std::uint32_t seed = 1, const CancelToken* cancel = nullptr) const;
private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace medialoop
