#pragma once
// Internal: the two planes tangent to a medial triangle's three spheres from inside, the flat
// sides of its slab; the simplification's quadrics and the envelope's mesh are built on them.
#include "medialoop/medial/MedialMesh.h"

#include <vector>

namespace medialoop {

// Unit NORMAL and OFFSET with normal . c_i + r_i = offset for the triangle's spheres (c_i, r_i):
// sphere i touches the plane at c_i + r_i normal.
struct SlabPlane {
    Vec3 normal;
    double offset;
};

// None when the triangle is degenerate or a sphere holds the others' tangent cone.
std::vector<SlabPlane> slabPlanes(const MedialMesh& mesh, const Tri& t);

}  // namespace medialoop
