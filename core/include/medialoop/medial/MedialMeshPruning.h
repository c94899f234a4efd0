#pragma once
// Pruning of a medial mesh (MedialMesh.h) by the angle its spheres see their two touch points
// under (the theta-medial axis of Foskey, Lin and Manocha 2003; Amenta's poles use the same
// measure): near a sheet's focal rim the foot and the touch point merge and the angle goes to 0,
// and the spikes towards every curvature ridge and the fins the sampled union of balls leaves at
// the rims are such parts. A thin plate keeps its sheet (its spheres see their touch points
// under nearly 180 degrees), unlike a pruning by the chord length (the lambda-medial axis), which
// took bunny440's ears. The parts are removed by elementary collapses from the outside in (a
// triangle with a free edge, an edge with a free end, when all their vertices' angles are below
// the threshold), so the pruned mesh keeps the homotopy type: chi and the components stay, and
// no simplex with a vertex above the threshold is touched.
#include "medialoop/medial/MedialMesh.h"
#include "medialoop/surface/Tessellation.h"

namespace medialoop {

// Per vertex of MESH (of SIDE's SPHERES over FOOT): the angle in degrees between its foot and its
// touch point seen from the centre; 0 for a sphere without a second touch point (focal, singular).
std::vector<double> medialAngles(const MedialMesh& mesh, const Tessellation& foot, const MedialSpheres& spheres,
                                 MedialSide side);

struct MedialPruningStatistics {
    int triangles = 0, edges = 0, vertices = 0;  // removed
};

// Collapses away what only vertices with SIGNIFICANCE below THRESHOLD span (see above).
MedialMesh pruneMedialMesh(const MedialMesh& mesh, const std::vector<double>& significance, double threshold,
                           MedialPruningStatistics* statistics = nullptr);

// Fins: patches (triangles joined across edges of two triangles) of at most MAX_TRIANGLES that
// touch an edge of three or more, as the collapses leave them standing on the sheets; each goes
// through its free edges (elementary collapses) as far as it can, and the edges it leaves in no
// triangle go with their free ends. Large patches, the sheets, are never touched.
MedialMesh removeFins(const MedialMesh& mesh, int maxTriangles, MedialPruningStatistics* statistics = nullptr);
constexpr int kFinTriangles = 4;

// buildMedialMesh, then pruned at PRUNE_ANGLE degrees and its fins removed (0: neither).
MedialMesh buildPrunedMedialMesh(const Tessellation& foot, const MedialSpheres& spheres, MedialSide side, double pruneAngle,
                                 MedialMeshStatistics* statistics = nullptr, MedialPruningStatistics* pruning = nullptr,
                                 const ProgressCallback& progress = {}, const CancelToken* cancel = nullptr);

}  // namespace medialoop
