#pragma once
// Internal: CGAL's regular triangulation of weighted points (centres, squared radii) whose
// vertices carry the index of their sphere, hidden points discarded: power crust's power shape
// (PowerShape.cpp) and the medial mesh (MedialMesh.cpp) are subcomplexes of it.
#include "base/CgalKernel.h"

#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Regular_triangulation_cell_base_3.h>
#include <CGAL/Regular_triangulation_vertex_base_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

namespace medialoop::cgal {

using IndexedRegularVertex = CGAL::Triangulation_vertex_base_with_info_3<int, Kernel, CGAL::Regular_triangulation_vertex_base_3<Kernel>>;
using IndexedRegularCell = CGAL::Regular_triangulation_cell_base_3<Kernel, CGAL::Triangulation_cell_base_3<Kernel>,
                                                                   CGAL::Discard_hidden_points>;
using IndexedRegularTriangulation =
    CGAL::Regular_triangulation_3<Kernel, CGAL::Triangulation_data_structure_3<IndexedRegularVertex, IndexedRegularCell>>;

}  // namespace medialoop::cgal
