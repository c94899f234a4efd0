#pragma once
// Whether the limit surface intersects itself (seed ch. 5.6: the medial axis and lfs of such a
// surface are not defined, it bounds no solid): CGAL's Polygon_mesh_processing::
// self_intersections on a uniform tessellation, as a closed mesh, so that triangles sharing a
// vertex or an edge are not counted.
#include "medialoop/surface/LimitSurface.h"

namespace medialoop {

struct SelfIntersectionReport {
    int level = 0;               // the tessellation checked
    long triangles = 0;          // its triangle count
    long intersectingPairs = 0;  // pairs of its triangles that intersect (0: embedded)
};

// Checks the tessellation at LEVEL (at least 1); a fold of the limit surface that is
// smaller than its triangles can go unseen.
// The level the commands check at: about 20000 triangles (level 6 for a few hundred faces,
// level 1 for 20000 and more), so that the check takes well under a second.
int selfIntersectionCheckLevel(int controlFaces);

SelfIntersectionReport checkSelfIntersections(const LimitSurface& surface, int level = 6,
                                              const CancelToken* cancel = nullptr);

}  // namespace medialoop
