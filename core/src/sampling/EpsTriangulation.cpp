#include "medialoop/sampling/EpsTriangulation.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <stdexcept>

namespace medialoop {

std::vector<Tri> triangulatePatchSamples(const std::vector<Vec2>& uv, const std::array<std::vector<int>, 3>& boundary) {
    using K = CGAL::Exact_predicates_inexact_constructions_kernel;
    using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
    using Fb = CGAL::Constrained_triangulation_face_base_2<K>;
    using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
    using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
    CDT cdt;
    std::vector<CDT::Vertex_handle> handles(uv.size());
    for (std::size_t i = 0; i < uv.size(); ++i) {
        handles[i] = cdt.insert(K::Point_2(uv[i].x(), uv[i].y()));
        handles[i]->info() = int(i);
    }
    for (const auto& side : boundary)
        for (std::size_t i = 0; i + 1 < side.size(); ++i)
            if (handles[side[i]] != handles[side[i + 1]]) cdt.insert_constraint(handles[side[i]], handles[side[i + 1]]);
    std::vector<Tri> tris;
    tris.reserve(cdt.number_of_faces());
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
        // Exact dyadic inputs and exact predicates: a zero-area face would be a bug upstream.
        if (CGAL::orientation(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()) != CGAL::LEFT_TURN)
            throw std::logic_error("degenerate CDT face");
        tris.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
    }
    return tris;
}

}  // namespace medialoop
