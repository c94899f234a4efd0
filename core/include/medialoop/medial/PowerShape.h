#pragma once
// Power crust's medial complex (Amenta, Choi, Kolluri 2001; the seed's ch. 5.5.2): CGAL's
// regular triangulation of the Voronoi poles weighted by their squared radii, keeping the
// triangles whose three vertices are all inner poles (the inner soup) or all outer poles (the
// outer soup). Unlike buildMedialAxis it does not inherit the foot-point tessellation: its
// vertices are the distinct poles and its triangles the regular triangulation's own.
#include "medialoop/medial/MedialAxis.h"

namespace medialoop {

struct PowerShapeStatistics {
    int poles = 0;          // distinct bounded poles, inner and outer
    int hiddenPoles = 0;    // covered by the power cells of the others: no vertex
    int ambiguousPoles = 0; // inner pole of one sample and outer pole of another: in neither soup
    int mixedFacets = 0;    // finite facets with both inner and outer vertices
};

// POLES: voronoiPoles' spheres (medial/PointBaselines.h); unbounded ones are left out. A soup's
// points are its side's vertices in the order of their first foot point, its triangles sorted,
// so the result does not depend on the triangulation's memory layout. radii: the pole radii.
MedialAxis powerShape(const MedialSpheres& poles, PowerShapeStatistics* statistics = nullptr,
                      const ProgressCallback& progress = {}, const CancelToken* cancel = nullptr);

}  // namespace medialoop
