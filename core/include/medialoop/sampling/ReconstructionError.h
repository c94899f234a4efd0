#pragma once
// How far a candidate mesh (a reconstruction, a remesh, another program's output) is from the
// limit surface (seed ch. 6.3): distances in both directions and, with the candidate's
// vertices read as a sampling, its eps = max over the surface of d(p, V) / lfs(p).
#include "medialoop/medial/LfsOracle.h"
#include "medialoop/surface/PatchBvh.h"

#include <cstdint>
#include <vector>

namespace medialoop {

struct DistanceStats {
    std::vector<double> distances;  // per sample
    double hausdorff = 0;           // one-sided: the largest distance
    double rms = 0, mean = 0;
};

struct ReconstructionErrorOptions {
    std::size_t candidateSamples = 200000;  // points on the candidate, uniform by area
    int surfaceLevel = 16;                  // tessellation of the limit surface for the reverse direction
    std::uint32_t seed = 1;                 // area sampling (CGAL::Random): same seed, same samples
    double tauMesh = 1e-6;                  // closest-point tolerance (absolute)
};

struct ReconstructionError {
    DistanceStats candidateToSurface;  // area samples of the candidate -> limit surface (Newton closest point)
    DistanceStats surfaceToCandidate;  // limit-surface samples -> candidate (AABB tree)
    // Candidate vertices as a sampling: at every limit-surface sample p, d(p, V) / lfs(p).
    double vertexEps = 0;
    double vertexEpsAt[3] = {0, 0, 0};  // where the largest ratio is attained
};

// CANDIDATE: any triangle mesh with finite coordinates (need not be closed). LFS may be null
// (no vertex eps then).
// Throws InputError when a vertex of CANDIDATE lies more than 1e6 D (D: CONTROL's bounding-box
// diagonal) from CONTROL's bounding-box centre: no meaningful distance to the surface, and areas
// that overflow (coordinates of 1e300 sent CGAL's area sampler into endless recursion).
void checkCandidateNear(const TriMesh& candidate, const TriMesh& control);

ReconstructionError measureReconstructionError(const PatchBvh& bvh, const LfsOracle* lfs, const TriMesh& candidate,
                                               const ReconstructionErrorOptions& options,
                                               const ProgressCallback& progress = {},
                                               const CancelToken* cancel = nullptr);

}  // namespace medialoop
