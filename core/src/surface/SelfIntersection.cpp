#include "medialoop/surface/SelfIntersection.h"
#include "medialoop/base/Errors.h"
#include "medialoop/surface/Tessellation.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <vector>

namespace medialoop {

SelfIntersectionReport checkSelfIntersections(const LimitSurface& surface, int level, const CancelToken* cancel) {
    using K = CGAL::Exact_predicates_inexact_constructions_kernel;
    using Mesh = CGAL::Surface_mesh<K::Point_3>;
    namespace PMP = CGAL::Polygon_mesh_processing;
    const Tessellation t = tessellate(surface, level, {}, cancel);
    std::vector<K::Point_3> points;
    points.reserve(t.vertices.size());
    for (const auto& v : t.vertices) points.emplace_back(v.geom.p.x(), v.geom.p.y(), v.geom.p.z());
    std::vector<std::vector<std::size_t>> faces;
    faces.reserve(t.triangles.size());
    for (const Tri& f : t.triangles) faces.push_back({std::size_t(f[0]), std::size_t(f[1]), std::size_t(f[2])});
    Mesh mesh;
    PMP::polygon_soup_to_polygon_mesh(points, faces, mesh);
    if (cancel && cancel->cancelled()) throw Cancelled();
    std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
    PMP::self_intersections(mesh, std::back_inserter(pairs));
    SelfIntersectionReport r;
    r.level = level;
    r.triangles = long(t.triangles.size());
    r.intersectingPairs = long(pairs.size());
    return r;
}

int selfIntersectionCheckLevel(int controlFaces) {
    return std::clamp(int(std::sqrt(20000.0 / std::max(controlFaces, 1))), 1, 6);
}

}  // namespace medialoop
