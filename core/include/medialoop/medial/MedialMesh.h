#pragma once
// A clean medial mesh of one side (issue 25): one sheet per part of the medial axis instead of
// the two soups that inherit the foot tessellation (MedialAxis.h), which cover every sheet twice
// and self-intersect.
//
// Its complex is power crust's power shape (Amenta, Choi, Kolluri 2001) of the medial balls: the
// simplices of CGAL's regular triangulation of both sides' balls (centres weighted by r^2) whose
// vertices are all of one side. Two facts make it a medial mesh one can take away:
//  - by the nerve theorem it is homotopy equivalent to the union of that side's power cells,
//    which for dense foot points is the solid (inner side), so chi = 1 - g for a closed surface
//    of genus g; the outer side's is the bounded part of the complement's;
//  - as a subcomplex of a triangulation, no two of its simplices cross (checked exactly by
//    medialMeshSelfIntersections, MedialMeshCheck.h).
// The complex also holds flat tetrahedra where four centres of a sheet are near-coplanar; they
// are removed by elementary collapses (each keeps the homotopy type): a tetrahedron with a free
// face, then a triangle with a free edge, unless it is a sheet's own triangle (its dual power edge
// runs from the surface on one side to the surface on the other) or the edge was free before
// (a sheet's rim): the sheets are never eroded.
#include "medialoop/medial/MedialSpheres.h"

#include <array>
#include <vector>

namespace medialoop {

struct MedialMesh {
    // Vertices: medial spheres, in the order of their foot points.
    std::vector<Vec3> centres;
    std::vector<double> radii;
    std::vector<int> foot;  // foot point (tessellation vertex) of each sphere
    std::vector<SphereStatus> status;
    std::vector<std::array<int, 2>> edges;  // every edge, those of triangles and lone ones (sorted)
    std::vector<Tri> triangles;             // sorted vertex triples, sorted
    // Tetrahedra no collapse could remove (a cavity in the union of balls); none expected.
    std::vector<std::array<int, 4>> tetrahedra;
};

struct MedialMeshStatistics {
    int spheres = 0;          // bounded spheres given
    int hiddenSpheres = 0;    // covered by the others' power cells (or equal centres): no vertex
    int complexTetrahedra = 0;  // in the power shape before the collapses
    int complexTriangles = 0;
    int collapsedTetrahedra = 0;
    int collapsedTriangles = 0;  // removed with a free edge that a tetrahedron's collapse made free
};

enum class MedialSide { Inner, Outer };

// SIDE's medial mesh from both sides' spheres (computeMedialSpheres); unbounded spheres are no
// vertices. Deterministic: the same spheres give the same mesh, whatever the thread count.
MedialMesh buildMedialMesh(const MedialSpheres& spheres, MedialSide side, MedialMeshStatistics* statistics = nullptr,
                           const ProgressCallback& progress = {}, const CancelToken* cancel = nullptr);

}  // namespace medialoop
