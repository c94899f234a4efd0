#pragma once
// Exact points and normals of the Loop limit surface, from uniform Loop refinement and Loop's
// limit masks (Loop 1987; Hoppe et al. 1994), written here without OpenSubdiv: it is the
// independent reference that the evaluators, the sphere search and the lfs are checked
// against (sampling/ReferenceCheck.h), so it must share none of their code.
#include "medialoop/base/Progress.h"
#include "medialoop/base/TriMesh.h"

namespace medialoop {

struct LoopLimitPoints {
    int refinements = 0;        // Loop steps applied to the control mesh
    TriMesh refined;            // the refined control mesh; vertex i < V0 is control vertex i
    std::vector<Vec3> points;   // limit position of each refined vertex
    std::vector<Vec3> normals;  // unit outward limit normal of each refined vertex
};

// One uniform Loop step (Loop's original weights, as OpenSubdiv's Sdc uses): old vertices keep
// their indices, edge vertices follow. CONTROL must be a closed manifold triangle mesh.
TriMesh loopSubdivideOnce(const TriMesh& control);

// The fewest Loop steps (at most 8) that give at least MIN_POINTS vertices, then each vertex's
// limit point and normal from its one-ring.
LoopLimitPoints loopLimitPoints(const TriMesh& control, long minPoints, const CancelToken* cancel = nullptr);

}  // namespace medialoop
