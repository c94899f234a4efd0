#include "medialoop/medial/MedialMeshCheck.h"
#include "medial/TriangleCrossing.h"
#include "base/CgalKernel.h"
#include "medialoop/base/Errors.h"

#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <map>
#include <numeric>

namespace medialoop {

MedialMeshTopology medialMeshTopology(const MedialMesh& mesh) {
    MedialMeshTopology t;
    t.vertices = int(mesh.centres.size());
    t.edges = int(mesh.edges.size());
    t.triangles = int(mesh.triangles.size());
    t.tetrahedra = int(mesh.tetrahedra.size());
    t.eulerCharacteristic = t.vertices - t.edges + t.triangles - t.tetrahedra;

    std::map<std::array<int, 2>, int> trianglesAt;
    for (const auto& e : mesh.edges) trianglesAt[e] = 0;
    for (const Tri& f : mesh.triangles)
        for (int i = 0; i < 3; ++i) ++trianglesAt[{std::min(f[i], f[(i + 1) % 3]), std::max(f[i], f[(i + 1) % 3])}];
    for (const auto& [edge, n] : trianglesAt) {
        t.loneEdges += n == 0;
        t.rimEdges += n == 1;
        t.nonManifoldEdges += n >= 3;
    }

    std::vector<int> parent(mesh.centres.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto root = [&](int v) {
        while (parent[std::size_t(v)] != v) v = parent[std::size_t(v)] = parent[std::size_t(parent[std::size_t(v)])];
        return v;
    };
    for (const auto& e : mesh.edges) parent[std::size_t(root(e[0]))] = root(e[1]);
    for (std::size_t v = 0; v < parent.size(); ++v) t.components += root(int(v)) == int(v);
    return t;
}

namespace {
using cgal::Kernel;
using Point = Kernel::Point_3;

// Whether triangles A and B, which share the vertices listed in SHARED (as index pairs into A
// and B), meet anywhere else.
bool cross(const std::array<Point, 3>& a, const std::array<Point, 3>& b, int shared, const int sa[3], const int sb[3]) {
    if (shared == 0) return CGAL::do_intersect(Kernel::Triangle_3(a[0], a[1], a[2]), Kernel::Triangle_3(b[0], b[1], b[2]));
    if (shared == 3) return true;  // the same triangle twice
    // The corners of each triangle that are not shared.
    std::vector<int> ra, rb;
    for (int i = 0; i < 3; ++i) {
        if (std::find(sa, sa + shared, i) == sa + shared) ra.push_back(i);
        if (std::find(sb, sb + shared, i) == sb + shared) rb.push_back(i);
    }
    if (shared == 2) {
        // Two triangles on an edge PQ meet elsewhere only when they are coplanar and on the
        // same side of PQ.
        const Point& p = a[std::size_t(sa[0])];
        const Point& q = a[std::size_t(sa[1])];
        const Point& x = a[std::size_t(ra[0])];
        const Point& y = b[std::size_t(rb[0])];
        return CGAL::orientation(p, q, x, y) == CGAL::COPLANAR && CGAL::coplanar_orientation(p, q, x, y) == CGAL::POSITIVE;
    }
    // Sharing one vertex V: any other common point lies on a segment from V that leaves one of
    // the triangles through its opposite edge, inside the other triangle.
    const Kernel::Segment_3 oppositeA(a[std::size_t(ra[0])], a[std::size_t(ra[1])]);
    const Kernel::Segment_3 oppositeB(b[std::size_t(rb[0])], b[std::size_t(rb[1])]);
    return CGAL::do_intersect(oppositeA, Kernel::Triangle_3(b[0], b[1], b[2])) ||
           CGAL::do_intersect(oppositeB, Kernel::Triangle_3(a[0], a[1], a[2]));
}
}  // namespace

bool trianglesCross(const Tri& ia, const std::array<Vec3, 3>& pa, const Tri& ib, const std::array<Vec3, 3>& pb) {
    int shared = 0, sa[3], sb[3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (ia[std::size_t(i)] == ib[std::size_t(j)]) {
                sa[shared] = i;
                sb[shared] = j;
                ++shared;
            }
    const std::array<Point, 3> a{cgal::toPoint(pa[0]), cgal::toPoint(pa[1]), cgal::toPoint(pa[2])};
    const std::array<Point, 3> b{cgal::toPoint(pb[0]), cgal::toPoint(pb[1]), cgal::toPoint(pb[2])};
    return cross(a, b, shared, sa, sb);
}

long medialMeshSelfIntersections(const MedialMesh& mesh, const CancelToken* cancel) {
    using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;
    std::vector<Box> boxes;
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
        const Tri& t = mesh.triangles[f];
        auto at = [&](int k) { return cgal::toPoint(mesh.centres[std::size_t(t[std::size_t(k)])]).bbox(); };
        const auto box = at(0) + at(1) + at(2);
        boxes.emplace_back(box, f);
    }
    long crossings = 0;
    long tested = 0;
    auto test = [&](const Box& x, const Box& y) {
        if (cancel && (++tested & 4095) == 0 && cancel->cancelled()) throw Cancelled();
        const Tri& ta = mesh.triangles[x.info()];
        const Tri& tb = mesh.triangles[y.info()];
        auto corners = [&](const Tri& t) {
            return std::array<Vec3, 3>{mesh.centres[std::size_t(t[0])], mesh.centres[std::size_t(t[1])], mesh.centres[std::size_t(t[2])]};
        };
        crossings += trianglesCross(ta, corners(ta), tb, corners(tb));
    };
    CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), test);
    return crossings;
}

}  // namespace medialoop
