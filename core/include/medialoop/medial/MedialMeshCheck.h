#pragma once
// What a medial mesh (MedialMesh.h) must be, measured: its topology and whether any two of its
// triangles cross.
#include "medialoop/medial/MedialMesh.h"

namespace medialoop {

struct MedialMeshTopology {
    int vertices = 0, edges = 0, triangles = 0, tetrahedra = 0;
    int eulerCharacteristic = 0;  // V - E + F - T
    int components = 0;
    int rimEdges = 0;         // in one triangle: the medial axis' boundary
    int nonManifoldEdges = 0; // in three or more triangles: where sheets meet (junction curves)
    int loneEdges = 0;        // in no triangle: a curve-like part (a thin tube's axis)
};
MedialMeshTopology medialMeshTopology(const MedialMesh& mesh);

// Pairs of triangles that meet other than in their shared vertices or shared edge, decided with
// exact predicates (CGAL's box intersection and kernel tests), as PMP::self_intersections does
// for a manifold mesh: a medial mesh is non-manifold at its junctions, which PMP does not take.
long medialMeshSelfIntersections(const MedialMesh& mesh, const CancelToken* cancel = nullptr);

}  // namespace medialoop
