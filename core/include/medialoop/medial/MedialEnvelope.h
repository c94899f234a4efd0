#pragma once
// How well a medial mesh's envelope reconstructs the limit surface (issue 25): the envelope is
// the union of the spheres interpolated over its vertices (balls), edges (cones) and triangles
// (slabs), as Q-MAT measures it.
//
// The cones and slabs are taken as the union of interpolated balls on a barycentric grid whose
// spacing is at most a quarter of the smaller end radius (the union then lies within r / 128 of
// the exact envelope). Two one-sided errors, in units of D:
//  - surfaceToEnvelope: over the vertices of a uniform tessellation of the surface, the largest
//    |d(x)| with d(x) = min over the balls of |x - c| - r (the distance to the envelope outside
//    it, the depth of the deepest ball inside it);
//  - envelopeOutside: over the balls, the most one pokes out of the solid (r - distance of its
//    centre to the surface, or r + that distance for a centre outside).
// hausdorff is the larger of the two.
#include "medialoop/medial/MedialMesh.h"

namespace medialoop {

struct EnvelopeError {
    double surfaceToEnvelope = 0, meanSurfaceToEnvelope = 0;
    double envelopeOutside = 0;
    double hausdorff = 0;
    long surfaceSamples = 0;
    long envelopeBalls = 0;
};

// SAMPLE_LEVEL: the tessellation level of the surface samples (and of the surface the balls are
// measured against). OUTSIDE_IS_INNER: the mesh is of the inner side (its balls lie inside the
// surface); for the outer side, "outside" means inside the surface.
EnvelopeError medialEnvelopeError(const MedialMesh& mesh, const LimitSurface& surface, int sampleLevel,
                                  MedialSide side, const CancelToken* cancel = nullptr);

// The envelope's surfaces to look at (a soup, not the union's boundary): an icosphere of
// SPHERE_LEVEL per vertex, the cone touching both spheres of each edge in CONE_SEGMENTS
// quads, and the two flat sides of each triangle's slab.
TriMesh medialEnvelopeMesh(const MedialMesh& mesh, int sphereLevel = 2, int coneSegments = 16);

}  // namespace medialoop
