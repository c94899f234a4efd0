#pragma once
// Operations that make new control meshes: Loop refinement (same limit surface, smaller
// Gregory caps; the seed's CUBOID2LOOP) and quadric decimation (the seed's 300-500-face
// control meshes).
#include "medialoop/base/Progress.h"
#include "medialoop/base/TriMesh.h"

namespace medialoop {

// TIMES uniform Loop subdivision steps through OpenSubdiv's Far refiner.
TriMesh loopRefine(const TriMesh& control, int times);

// Garland-Heckbert edge collapse (CGAL) down to about TARGET_FACES faces, keeping the mesh
// closed and manifold. Throws InputError if the target is impossible.
TriMesh decimate(const TriMesh& mesh, int targetFaces);

}  // namespace medialoop
