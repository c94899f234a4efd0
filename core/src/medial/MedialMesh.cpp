#include "medialoop/medial/MedialMesh.h"
#include "medial/IndexedRegularTriangulation.h"

#include <algorithm>
#include <deque>
#include <map>
#include <limits>
#include <tuple>

namespace medialoop {
namespace {
using cgal::Kernel;
using Regular = cgal::IndexedRegularTriangulation;

using Edge = std::array<int, 2>;
using Tet = std::array<int, 4>;
// A triangle off the sheets is a fin to collapse when its longest edge is longer than this many
// times the median of the sheet triangles' (bunny440 at l = 4: 2,171 junction edges at 1,
// 4,894 at 3, where long fins stay; below 1 the sheets' own small triangles go and leave slits).
constexpr double kSpikeFactor = 1.0;

template <std::size_t N>
std::array<int, N> sorted(std::array<int, N> a) {
    std::sort(a.begin(), a.end());
    return a;
}

// The alpha complex as sorted vertex tuples (indices into the given spheres), each list sorted,
// so that the collapses below do not depend on the triangulation's memory layout.
struct Complex {
    std::vector<Tet> tets;
    std::vector<Tri> triangles;
    // Per triangle: both its cells in the triangulation hold a vertex of the other side (or are
    // infinite), so its dual power edge runs from the surface on one side of its sheet to the
    // surface on the other: a triangle of the sheet itself, never collapsed. A flat tetrahedron's
    // faces end at the power vertex inside where four cells meet.
    std::vector<char> through;
    std::vector<Edge> edges;
    std::vector<int> vertices;
};

// The simplices of RT whose vertices all have SIDE's label, as sorted tuples of sphere indices,
// each list sorted, so that the collapses below do not depend on the triangulation's memory.
Complex sideComplex(const Regular& rt, const std::vector<unsigned char>& label, unsigned char side) {
    Complex c;
    auto onSide = [&](Regular::Vertex_handle v) { return !rt.is_infinite(v) && label[std::size_t(v->info())] == side; };
    for (auto v = rt.finite_vertices_begin(); v != rt.finite_vertices_end(); ++v)
        if (onSide(v)) c.vertices.push_back(v->info());
    for (auto e = rt.finite_edges_begin(); e != rt.finite_edges_end(); ++e) {
        const auto a = e->first->vertex(e->second), b = e->first->vertex(e->third);
        if (onSide(a) && onSide(b)) c.edges.push_back(sorted(Edge{a->info(), b->info()}));
    }
    auto hasOther = [&](Regular::Cell_handle cell) {
        for (int k = 0; k < 4; ++k)
            if (!onSide(cell->vertex(k))) return true;
        return false;
    };
    std::vector<std::pair<Tri, char>> triangles;
    for (auto f = rt.finite_facets_begin(); f != rt.finite_facets_end(); ++f) {
        Tri t{};
        bool all = true;
        for (int k = 0, j = 0; k < 4 && all; ++k) {
            if (k == f->second) continue;
            all = onSide(f->first->vertex(k));
            t[std::size_t(j++)] = f->first->vertex(k)->info();
        }
        if (all) triangles.emplace_back(sorted(t), hasOther(f->first) && hasOther(f->first->neighbor(f->second)));
    }
    std::sort(triangles.begin(), triangles.end());
    for (const auto& [t, through] : triangles) {
        c.triangles.push_back(t);
        c.through.push_back(through);
    }
    for (auto cell = rt.finite_cells_begin(); cell != rt.finite_cells_end(); ++cell) {
        bool all = true;
        for (int k = 0; k < 4 && all; ++k) all = onSide(cell->vertex(k));
        if (all)
            c.tets.push_back(sorted(Tet{cell->vertex(0)->info(), cell->vertex(1)->info(), cell->vertex(2)->info(),
                                        cell->vertex(3)->info()}));
    }
    std::sort(c.vertices.begin(), c.vertices.end());
    std::sort(c.edges.begin(), c.edges.end());
    std::sort(c.tets.begin(), c.tets.end());
    return c;
}

std::array<Tri, 4> facesOf(const Tet& t) {
    return {Tri{t[1], t[2], t[3]}, Tri{t[0], t[2], t[3]}, Tri{t[0], t[1], t[3]}, Tri{t[0], t[1], t[2]}};
}
std::array<Edge, 3> edgesOf(const Tri& t) { return {Edge{t[0], t[1]}, Edge{t[0], t[2]}, Edge{t[1], t[2]}}; }

// Elementary collapses, in a fixed order: first every tetrahedron with a free face (a face of
// no other tetrahedron), then every triangle off the sheets with a free edge that was not free
// in the power shape. A flat tetrahedron of a sheet goes with one face, and the face beside it
// across the diagonal the collapse freed goes with that diagonal: the sheet keeps the other two.
void collapse(Complex& c, const std::vector<Vec3>& centre, MedialMeshStatistics& stats) {
    auto longestEdge = [&](const Tri& t) {
        double l = 0;
        for (const Edge& e : edgesOf(t)) l = std::max(l, (centre[std::size_t(e[0])] - centre[std::size_t(e[1])]).norm());
        return l;
    };
    std::vector<double> size(c.triangles.size());
    for (std::size_t f = 0; f < c.triangles.size(); ++f) size[f] = longestEdge(c.triangles[f]);
    std::vector<double> sheetSizes;
    for (std::size_t f = 0; f < c.triangles.size(); ++f)
        if (c.through[f]) sheetSizes.push_back(size[f]);
    double spike = std::numeric_limits<double>::infinity();
    if (!sheetSizes.empty()) {
        std::nth_element(sheetSizes.begin(), sheetSizes.begin() + long(sheetSizes.size() / 2), sheetSizes.end());
        spike = kSpikeFactor * sheetSizes[sheetSizes.size() / 2];
    }
    std::map<Tri, int> triangleId;
    for (std::size_t i = 0; i < c.triangles.size(); ++i) triangleId.emplace(c.triangles[i], int(i));
    std::map<Edge, int> edgeId;
    for (std::size_t i = 0; i < c.edges.size(); ++i) edgeId.emplace(c.edges[i], int(i));

    std::vector<std::vector<int>> tetsOfTriangle(c.triangles.size());
    for (std::size_t t = 0; t < c.tets.size(); ++t)
        for (const Tri& f : facesOf(c.tets[t])) tetsOfTriangle[std::size_t(triangleId.at(f))].push_back(int(t));
    std::vector<std::vector<int>> trianglesOfEdge(c.edges.size());
    for (std::size_t f = 0; f < c.triangles.size(); ++f)
        for (const Edge& e : edgesOf(c.triangles[f])) trianglesOfEdge[std::size_t(edgeId.at(e))].push_back(int(f));

    std::vector<char> tetAlive(c.tets.size(), 1), triangleAlive(c.triangles.size(), 1), edgeAlive(c.edges.size(), 1);
    std::vector<int> tetCount(c.triangles.size()), triangleCount(c.edges.size());
    for (std::size_t f = 0; f < c.triangles.size(); ++f) tetCount[f] = int(tetsOfTriangle[f].size());
    for (std::size_t e = 0; e < c.edges.size(); ++e) triangleCount[e] = int(trianglesOfEdge[e].size());
    const std::vector<int> rimCount = triangleCount;  // an edge free here is a sheet's rim

    auto removeTriangle = [&](int f) {
        triangleAlive[std::size_t(f)] = 0;
        for (const Edge& e : edgesOf(c.triangles[std::size_t(f)])) --triangleCount[std::size_t(edgeId.at(e))];
    };

    std::deque<int> tetQueue;
    for (std::size_t t = 0; t < c.tets.size(); ++t) tetQueue.push_back(int(t));
    while (!tetQueue.empty()) {
        const int t = tetQueue.front();
        tetQueue.pop_front();
        if (!tetAlive[std::size_t(t)]) continue;
        // A free face off the sheets if there is one (the lowest index of the best kind).
        int freeFace = -1;
        for (const Tri& f : facesOf(c.tets[std::size_t(t)])) {
            const int id = triangleId.at(f);
            if (tetCount[std::size_t(id)] != 1) continue;
            if (freeFace < 0 || std::tuple(c.through[std::size_t(id)], -size[std::size_t(id)], id) <
                                    std::tuple(c.through[std::size_t(freeFace)], -size[std::size_t(freeFace)], freeFace))
                freeFace = id;
        }
        if (freeFace < 0) continue;  // may become collapsible when a neighbour goes
        tetAlive[std::size_t(t)] = 0;
        ++stats.collapsedTetrahedra;
        for (const Tri& f : facesOf(c.tets[std::size_t(t)])) {
            const int id = triangleId.at(f);
            --tetCount[std::size_t(id)];
            for (int other : tetsOfTriangle[std::size_t(id)])
                if (tetAlive[std::size_t(other)]) tetQueue.push_back(other);
        }
        removeTriangle(freeFace);
    }

    std::deque<int> edgeQueue;
    for (std::size_t e = 0; e < c.edges.size(); ++e) edgeQueue.push_back(int(e));
    while (!edgeQueue.empty()) {
        const int e = edgeQueue.front();
        edgeQueue.pop_front();
        if (!edgeAlive[std::size_t(e)] || triangleCount[std::size_t(e)] != 1 || rimCount[std::size_t(e)] < 2) continue;
        int face = -1;
        for (int f : trianglesOfEdge[std::size_t(e)])
            if (triangleAlive[std::size_t(f)]) face = f;
        // A sheet triangle stays, and so does a face of a tetrahedron no collapse removed.
        if (c.through[std::size_t(face)] || tetCount[std::size_t(face)] != 0) continue;
        if (size[std::size_t(face)] <= spike) continue;
        edgeAlive[std::size_t(e)] = 0;
        removeTriangle(face);
        ++stats.collapsedTriangles;
        for (const Edge& other : edgesOf(c.triangles[std::size_t(face)])) edgeQueue.push_back(edgeId.at(other));
    }

    auto keep = [](auto& items, const std::vector<char>& alive) {
        std::size_t n = 0;
        for (std::size_t i = 0; i < items.size(); ++i)
            if (alive[i]) items[n++] = items[i];
        items.resize(n);
    };
    keep(c.tets, tetAlive);
    keep(c.triangles, triangleAlive);
    keep(c.edges, edgeAlive);
}

}  // namespace

MedialMesh buildMedialMesh(const MedialSpheres& spheres, MedialSide side, MedialMeshStatistics* statistics,
                           const ProgressCallback& progress, const CancelToken* cancel) {
    MedialMeshStatistics stats;
    StageProgress stage("medial mesh", 3, progress, cancel);
    // Both sides' balls in one triangulation: an inner and an outer ball tangent at the same
    // foot point have the tangent plane there as their power bisector, so the two sides' power
    // cells part along the surface. Unbounded outer balls take part as their finite stand-ins
    // (kUnboundedRadiusFactor D, nearly half-spaces): they keep the inner cells from meeting
    // outside a convex region; they are never vertices of the outer mesh.
    enum : unsigned char { kInnerLabel = 1, kOuterLabel = 2, kStandIn = 3 };
    const std::size_t n = spheres.inner.size();
    std::vector<unsigned char> label(2 * n);
    std::vector<std::pair<Regular::Weighted_point, int>> weighted;
    weighted.reserve(2 * n);
    for (std::size_t i = 0; i < 2 * n; ++i) {
        const bool inner = i < n;
        const MedialSphere& s = inner ? spheres.inner[i] : spheres.outer[i - n];
        label[i] = inner ? kInnerLabel : s.status == SphereStatus::Unbounded ? kStandIn : kOuterLabel;
        if (inner && s.status == SphereStatus::Unbounded) continue;  // no such inner ball of a closed surface
        weighted.emplace_back(Regular::Weighted_point(cgal::toPoint(s.centre), s.radius * s.radius), int(i));
    }
    const unsigned char wanted = side == MedialSide::Inner ? kInnerLabel : kOuterLabel;
    stats.spheres = int(std::count(label.begin(), label.end(), wanted));
    const Regular rt(weighted.begin(), weighted.end());  // spatial sort inside: independent of the order
    stage.step();
    Complex c = sideComplex(rt, label, wanted);
    stats.hiddenSpheres = stats.spheres - int(c.vertices.size());
    stats.complexTetrahedra = int(c.tets.size());
    stats.complexTriangles = int(c.triangles.size());
    stage.step();
    std::vector<Vec3> centre(label.size(), Vec3::Zero());
    for (int v : c.vertices)
        centre[std::size_t(v)] = std::size_t(v) < n ? spheres.inner[std::size_t(v)].centre : spheres.outer[std::size_t(v) - n].centre;
    collapse(c, centre, stats);

    const std::size_t offset = side == MedialSide::Inner ? 0 : n;
    const std::vector<MedialSphere>& list = side == MedialSide::Inner ? spheres.inner : spheres.outer;
    MedialMesh mesh;
    std::vector<int> index(label.size(), -1);
    for (int v : c.vertices) {
        const MedialSphere& s = list[std::size_t(v) - offset];
        index[std::size_t(v)] = int(mesh.centres.size());
        mesh.centres.push_back(s.centre);
        mesh.radii.push_back(s.radius);
        mesh.foot.push_back(v - int(offset));
        mesh.status.push_back(s.status);
    }
    // c.vertices is sorted, so the renumbering keeps every tuple sorted and every list in order.
    for (const Edge& e : c.edges) mesh.edges.push_back({index[std::size_t(e[0])], index[std::size_t(e[1])]});
    for (const Tri& t : c.triangles)
        mesh.triangles.push_back({index[std::size_t(t[0])], index[std::size_t(t[1])], index[std::size_t(t[2])]});
    for (const Tet& t : c.tets)
        mesh.tetrahedra.push_back({index[std::size_t(t[0])], index[std::size_t(t[1])], index[std::size_t(t[2])],
                                   index[std::size_t(t[3])]});
    stage.step();
    stage.finish();
    if (statistics) *statistics = stats;
    return mesh;
}

}  // namespace medialoop
