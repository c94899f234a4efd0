#pragma once
// Internal: a CGAL AABB tree over a vector of triangles, for distance queries to triangle
// sets (MA soups, candidate meshes). Build it after the vector is final and call
// accelerate_distance_queries() before concurrent queries, so that they only read.
#include "base/CgalKernel.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>

#include <vector>

namespace medialoop::cgal {

using Triangle = Kernel::Triangle_3;
using TriangleTree = CGAL::AABB_tree<
    CGAL::AABB_traits<Kernel, CGAL::AABB_triangle_primitive<Kernel, std::vector<Triangle>::const_iterator>>>;

}  // namespace medialoop::cgal
