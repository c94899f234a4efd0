#include "medialoop/mesh/ControlMeshOps.h"
#include "medialoop/base/Parameters.h"
#include "medialoop/base/Errors.h"
#include "medialoop/mesh/MeshValidation.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/GarlandHeckbert_plane_policies.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

namespace medialoop {

TriMesh decimate(const TriMesh& mesh, int targetFaces) {
    using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
    using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
    namespace SMS = CGAL::Surface_mesh_simplification;
    checkRange(kDecimateFaces, targetFaces);
    if (targetFaces >= int(mesh.faces.size())) return mesh;

    std::vector<Kernel::Point_3> pts;
    for (const Vec3& p : mesh.points) pts.emplace_back(p.x(), p.y(), p.z());
    std::vector<std::vector<std::size_t>> polys;
    for (const Tri& f : mesh.faces) polys.push_back({std::size_t(f[0]), std::size_t(f[1]), std::size_t(f[2])});
    Mesh sm;
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(pts, polys, sm);

    // A closed triangle mesh has E = 3F/2, so the edge count fixes the face count.
    SMS::Count_stop_predicate<Mesh> stop(std::size_t(targetFaces) * 3 / 2);
    SMS::GarlandHeckbert_plane_policies<Mesh, Kernel> policies(sm);
    SMS::edge_collapse(sm, stop, CGAL::parameters::get_cost(policies.get_cost()).get_placement(policies.get_placement()));
    sm.collect_garbage();

    TriMesh out;
    for (auto v : sm.vertices()) {
        const auto& p = sm.point(v);
        out.points.emplace_back(p.x(), p.y(), p.z());
    }
    for (auto f : sm.faces()) {
        Tri t{};
        int i = 0;
        for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) t[i++] = int(v.idx());
        out.faces.push_back(t);
    }
    if (std::string problem = checkClosedManifold(out); !problem.empty())
        throw InputError("decimation broke the mesh: " + problem);
    return out;
}

}  // namespace medialoop
