#pragma once
// How far a candidate mesh (a reconstruction, a remesh, another program's output) is from the
// limit surface (seed ch. 6.3): distances in both directions and, with the candidate's
// vertices read as a sampling, its eps = max over the surface of d(p, V) / lfs(p).
#include "medialoop/medial/LfsOracle.h"
#include "medialoop/surface/PatchBvh.h"

#include <cstdint>
#include <string>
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
    // delta (absolute): the vertex eps leaves out the surface within delta of a singular EV,
    // as every eps-guarantee here does (EpsSampling.h), and reports the largest ratio there apart.
    double singularRadius = 0;
};

struct ReconstructionError {
    DistanceStats candidateToSurface;  // area samples of the candidate -> limit surface (Newton closest point)
    DistanceStats surfaceToCandidate;  // limit-surface samples -> candidate (AABB tree)
    // Candidate vertices as a sampling: at every limit-surface sample p, d(p, V) / lfs(p).
    double vertexEps = 0;                // outside the delta-disks
    double vertexEpsAt[3] = {0, 0, 0};  // where the largest ratio is attained
    double vertexEpsWithinDelta = 0;     // the largest ratio inside them (0 if none)
    long pointsWithinDelta = 0;          // surface samples left out of vertexEps
};

// A candidate file as a triangle mesh (OBJ, OFF, PLY, STL; need not be closed or manifold): a
// polygon other than a triangle, or an index out of range, is an InputError naming it.
TriMesh readCandidateMesh(const std::string& path);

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
