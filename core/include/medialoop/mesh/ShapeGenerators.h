#pragma once
// Analytic test shapes of the seed (ch. 5.2.3, 5.3), generated rather than shipped.
#include "medialoop/base/TriMesh.h"

namespace medialoop {

// Regular torus triangulation: nu x nv grid on the torus of radii R > r > 0, every vertex of
// valence 6 (the seed's TORUS128x64 is torus(3, 1, 128, 64)).
TriMesh makeTorus(double R, double r, int nu, int nv);

// Box [-sx/2, sx/2] x [-sy/2, sy/2] x [-sz/2, sz/2] split into 12 triangles with every
// diagonal at the corners (-,-,-) and (+,+,+): those two are regular (valence 6), the other
// six are extraordinary (valence 4). The seed's CUBOID.
TriMesh makeCuboid(double sx, double sy, double sz);

// Plus-shaped prism, arms 3 * HALF_WIDTH long from the centre and 2 * HALF_WIDTH wide, HEIGHT
// high, capped by fans around one centre vertex per cap (valence 12: singular): four concave
// edges give the limit surface an outer medial axis, and its flat faces put coplanar foot
// points in the Voronoi baselines' way. (half width 0.5, height 0.8: the explorer tests' cross.)
TriMesh makeCrossPrism(double halfWidth, double height);

// Icosahedron split LEVEL times at edge midpoints, vertices on the unit sphere.
TriMesh makeIcosphere(int level);

}  // namespace medialoop
