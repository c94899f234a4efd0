// Plane sections by one loop over the triangles. CGAL::Polygon_mesh_slicer would need a
// halfedge mesh and an AABB tree built per input: the MA soups are no polygon meshes
// (non-manifold, with triangles dropped at unbounded spheres), and the explorer cuts each
// input once per plane position, where the O(n) loop (a few ms for 10^5 triangles) is
// cheaper than building the tree.
#include "medialoop/base/PlaneSection.h"

#include "medialoop/base/Geometry.h"

#include <cmath>
#include <unordered_map>

namespace medialoop {

namespace {

// The cut segments as a graph: nodes are cut edges (one point each), segments join two.
struct SectionGraph {
    std::vector<Vec3> nodes;
    std::vector<std::array<int, 2>> segments;
    std::vector<std::vector<int>> incident;  // node -> segments
};

SectionGraph buildGraph(const std::vector<Vec3>& points, const std::vector<Tri>& triangles, const Plane& plane) {
    SectionGraph g;
    std::vector<double> d(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) d[i] = plane.distance(points[i]);
    std::unordered_map<std::uint64_t, int> nodeOfEdge;
    auto node = [&](int a, int b) {
        const auto [it, added] = nodeOfEdge.emplace(edgeKey(a, b), int(g.nodes.size()));
        if (added) {
            // Interpolate from the lower index, so that both triangles of the edge get the
            // same point bit for bit.
            if (a > b) std::swap(a, b);
            const double da = d[std::size_t(a)], db = d[std::size_t(b)];
            const double t = da / (da - db);
            g.nodes.push_back(points[std::size_t(a)] + t * (points[std::size_t(b)] - points[std::size_t(a)]));
        }
        return it->second;
    };
    for (const Tri& t : triangles) {
        int cut[2], n = 0;
        for (int k = 0; k < 3; ++k) {
            const int a = t[std::size_t(k)], b = t[std::size_t((k + 1) % 3)];
            if ((d[std::size_t(a)] >= 0) != (d[std::size_t(b)] >= 0) && n < 2) cut[n++] = node(a, b);
        }
        if (n == 2 && cut[0] != cut[1]) g.segments.push_back({cut[0], cut[1]});
    }
    g.incident.resize(g.nodes.size());
    for (std::size_t s = 0; s < g.segments.size(); ++s)
        for (int e : g.segments[s]) g.incident[std::size_t(e)].push_back(int(s));
    return g;
}

// Walks from node START along unused segment S while the nodes reached have exactly two
// segments; closed when it comes back to START.
SectionPolyline walk(const SectionGraph& g, int start, int s, std::vector<char>& used) {
    SectionPolyline line;
    line.points.push_back(g.nodes[std::size_t(start)]);
    int at = start;
    while (s >= 0 && !used[std::size_t(s)]) {
        used[std::size_t(s)] = 1;
        const auto& seg = g.segments[std::size_t(s)];
        at = seg[0] == at ? seg[1] : seg[0];
        if (at == start) {
            line.closed = true;
            break;
        }
        line.points.push_back(g.nodes[std::size_t(at)]);
        const auto& inc = g.incident[std::size_t(at)];
        s = inc.size() == 2 ? (inc[0] == s ? inc[1] : inc[0]) : -1;
    }
    return line;
}

}  // namespace

PlaneSection sectionTriangles(const std::vector<Vec3>& points, const std::vector<Tri>& triangles, const Plane& plane) {
    const SectionGraph g = buildGraph(points, triangles, plane);
    PlaneSection out;
    out.segments = g.segments.size();
    std::vector<char> used(g.segments.size(), 0);
    // Open chains first, from their ends and branch points, then the cycles that remain.
    for (std::size_t n = 0; n < g.nodes.size(); ++n)
        if (g.incident[n].size() != 2)
            for (int s : g.incident[n])
                if (!used[std::size_t(s)]) out.polylines.push_back(walk(g, int(n), s, used));
    for (std::size_t s = 0; s < g.segments.size(); ++s)
        if (!used[s]) out.polylines.push_back(walk(g, g.segments[s][0], int(s), used));
    return out;
}

std::optional<SectionCircle> sectionSphere(const Vec3& centre, double radius, const Plane& plane) {
    const double d = plane.distance(centre);
    if (!(std::abs(d) < radius)) return std::nullopt;
    return SectionCircle{centre - d * plane.normal, std::sqrt(radius * radius - d * d)};
}

void planeAxes(const Plane& plane, Vec3& u, Vec3& v) {
    const Vec3& n = plane.normal;
    v = Vec3::UnitZ() - n.z() * n;
    if (v.norm() < 1e-6) v = Vec3::UnitY() - n.y() * n;
    v.normalize();
    u = v.cross(n);
}

}  // namespace medialoop
