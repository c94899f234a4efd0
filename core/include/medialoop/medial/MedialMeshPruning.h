#pragma once
// Pruning of a medial mesh (MedialMesh.h) to its lambda-medial axis (Chazal and Lieutier 2005):
// the parts whose spheres touch the surface at two points closer than lambda (the chord between
// foot and touch point) are the medial axis of features below lambda, spikes towards every
// curvature ridge and fins the sampled union of balls leaves at the sheets' rims. They are
// removed by elementary collapses from the outside in (a triangle with a free edge, an edge
// with a free end, when all their vertices' chords are below lambda), so the pruned mesh keeps
// the homotopy type: chi and the components stay, and no sheet that a chord above lambda holds
// is touched.
#include "medialoop/medial/MedialMesh.h"
#include "medialoop/surface/Tessellation.h"

namespace medialoop {

// Per vertex of MESH (of SIDE's SPHERES over FOOT): |touch point - foot point|; 0 for a sphere
// without a second touch point (focal, singular).
std::vector<double> medialChords(const MedialMesh& mesh, const Tessellation& foot, const MedialSpheres& spheres,
                                 MedialSide side);

struct MedialPruningStatistics {
    int triangles = 0, edges = 0, vertices = 0;  // removed
};

MedialMesh pruneMedialMesh(const MedialMesh& mesh, const std::vector<double>& chord, double lambda,
                           MedialPruningStatistics* statistics = nullptr);

// The foot tessellation's mean edge length: the scale below which the foot points resolve no
// feature, the default lambda.
double meanFootSpacing(const Tessellation& foot);

// buildMedialMesh, then pruned at lambda = PRUNE_FACTOR * meanFootSpacing(FOOT) (0: not pruned).
MedialMesh buildPrunedMedialMesh(const Tessellation& foot, const MedialSpheres& spheres, MedialSide side, double pruneFactor,
                                 MedialMeshStatistics* statistics = nullptr, MedialPruningStatistics* pruning = nullptr,
                                 const ProgressCallback& progress = {}, const CancelToken* cancel = nullptr);

}  // namespace medialoop
