#include "medialoop/medial/MedialMeshPruning.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>

namespace medialoop {

namespace {
// MESH without the vertices, edges and triangles whose flag is 0 (indices only drop out, so
// sorted tuples and lists stay sorted).
MedialMesh compacted(const MedialMesh& mesh, const std::vector<char>& vertexAlive, const std::vector<char>& edgeAlive,
                     const std::vector<char>& triangleAlive) {
    MedialMesh out;
    std::vector<int> index(mesh.centres.size(), -1);
    for (std::size_t v = 0; v < mesh.centres.size(); ++v) {
        if (!vertexAlive[v]) continue;
        index[v] = int(out.centres.size());
        out.centres.push_back(mesh.centres[v]);
        out.radii.push_back(mesh.radii[v]);
        out.foot.push_back(mesh.foot[v]);
        out.status.push_back(mesh.status[v]);
    }
    for (std::size_t e = 0; e < mesh.edges.size(); ++e)
        if (edgeAlive[e]) out.edges.push_back({index[std::size_t(mesh.edges[e][0])], index[std::size_t(mesh.edges[e][1])]});
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
        if (triangleAlive[f]) {
            const Tri& t = mesh.triangles[f];
            out.triangles.push_back({index[std::size_t(t[0])], index[std::size_t(t[1])], index[std::size_t(t[2])]});
        }
    for (const auto& t : mesh.tetrahedra)
        out.tetrahedra.push_back({index[std::size_t(t[0])], index[std::size_t(t[1])], index[std::size_t(t[2])], index[std::size_t(t[3])]});
    return out;
}
}  // namespace

std::vector<double> medialAngles(const MedialMesh& mesh, const Tessellation& foot, const MedialSpheres& spheres,
                                 MedialSide side) {
    const std::vector<MedialSphere>& list = side == MedialSide::Inner ? spheres.inner : spheres.outer;
    std::vector<double> angle(mesh.centres.size(), 0.0);
    for (std::size_t v = 0; v < angle.size(); ++v) {
        const std::size_t f = std::size_t(mesh.foot[v]);
        const MedialSphere& s = list[f];
        if (s.status != SphereStatus::Converged && s.status != SphereStatus::IterationCap) continue;
        const Vec3 a = foot.vertices[f].geom.p - s.centre, b = s.touch - s.centre;
        angle[v] = std::atan2(a.cross(b).norm(), a.dot(b)) * 180 / M_PI;
    }
    return angle;
}

MedialMesh pruneMedialMesh(const MedialMesh& mesh, const std::vector<double>& significance, double threshold,
                           MedialPruningStatistics* statistics) {
    using Edge = std::array<int, 2>;
    MedialPruningStatistics stats;
    if (!mesh.tetrahedra.empty() || !(threshold > 0)) {  // a tetrahedron's faces are not free to go
        if (statistics) *statistics = stats;
        return mesh;
    }
    std::map<Edge, int> edgeId;
    for (std::size_t e = 0; e < mesh.edges.size(); ++e) edgeId.emplace(mesh.edges[e], int(e));
    auto edgesOf = [](const Tri& t) { return std::array<Edge, 3>{Edge{t[0], t[1]}, Edge{t[0], t[2]}, Edge{t[1], t[2]}}; };
    std::vector<std::vector<int>> trianglesOfEdge(mesh.edges.size()), edgesOfVertex(mesh.centres.size());
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
        for (const Edge& e : edgesOf(mesh.triangles[f])) trianglesOfEdge[std::size_t(edgeId.at(e))].push_back(int(f));
    for (std::size_t e = 0; e < mesh.edges.size(); ++e)
        for (int v : mesh.edges[e]) edgesOfVertex[std::size_t(v)].push_back(int(e));
    std::vector<int> triangleCount(mesh.edges.size()), edgeCount(mesh.centres.size());
    for (std::size_t e = 0; e < mesh.edges.size(); ++e) triangleCount[e] = int(trianglesOfEdge[e].size());
    for (std::size_t v = 0; v < mesh.centres.size(); ++v) edgeCount[v] = int(edgesOfVertex[v].size());
    std::vector<char> triangleAlive(mesh.triangles.size(), 1), edgeAlive(mesh.edges.size(), 1), vertexAlive(mesh.centres.size(), 1);
    auto small = [&](int v) { return significance[std::size_t(v)] < threshold; };

    // Edges to look at, in index order first: a free edge whose triangle is all small goes with
    // it; a lone edge with a free small end goes with that end.
    std::deque<int> queue;
    for (std::size_t e = 0; e < mesh.edges.size(); ++e) queue.push_back(int(e));
    while (!queue.empty()) {
        const int e = queue.front();
        queue.pop_front();
        if (!edgeAlive[std::size_t(e)]) continue;
        const Edge& ends = mesh.edges[std::size_t(e)];
        if (triangleCount[std::size_t(e)] == 1) {
            int face = -1;
            for (int f : trianglesOfEdge[std::size_t(e)])
                if (triangleAlive[std::size_t(f)]) face = f;
            const Tri& t = mesh.triangles[std::size_t(face)];
            if (!small(t[0]) || !small(t[1]) || !small(t[2])) continue;
            triangleAlive[std::size_t(face)] = 0;
            edgeAlive[std::size_t(e)] = 0;
            ++stats.triangles, ++stats.edges;
            for (int v : ends) --edgeCount[std::size_t(v)];
            for (const Edge& other : edgesOf(t)) {
                const int id = edgeId.at(other);
                --triangleCount[std::size_t(id)];
                queue.push_back(id);
            }
            for (int v : ends)
                for (int other : edgesOfVertex[std::size_t(v)]) queue.push_back(other);
        } else if (triangleCount[std::size_t(e)] == 0) {
            for (int k = 0; k < 2; ++k) {
                const int v = ends[std::size_t(k)];
                if (edgeCount[std::size_t(v)] != 1 || !small(v)) continue;
                edgeAlive[std::size_t(e)] = 0;
                vertexAlive[std::size_t(v)] = 0;
                ++stats.edges, ++stats.vertices;
                const int w = ends[std::size_t(1 - k)];
                --edgeCount[std::size_t(v)], --edgeCount[std::size_t(w)];
                for (int other : edgesOfVertex[std::size_t(w)]) queue.push_back(other);
                break;
            }
        }
    }

    if (statistics) *statistics = stats;
    return compacted(mesh, vertexAlive, edgeAlive, triangleAlive);
}

MedialMesh removeFins(const MedialMesh& mesh, int maxTriangles, MedialPruningStatistics* statistics) {
    using Edge = std::array<int, 2>;
    MedialPruningStatistics stats;
    if (!mesh.tetrahedra.empty() || maxTriangles <= 0) {
        if (statistics) *statistics = stats;
        return mesh;
    }
    auto key = [](int a, int b) { return Edge{std::min(a, b), std::max(a, b)}; };
    std::map<Edge, int> edgeId;
    for (std::size_t e = 0; e < mesh.edges.size(); ++e) edgeId.emplace(mesh.edges[e], int(e));
    std::vector<std::array<int, 3>> edgesOfTriangle(mesh.triangles.size());
    std::vector<std::vector<int>> trianglesOfEdge(mesh.edges.size()), edgesOfVertex(mesh.centres.size());
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
        for (int k = 0; k < 3; ++k) {
            const Tri& t = mesh.triangles[f];
            const int e = edgeId.at(key(t[std::size_t(k)], t[std::size_t((k + 1) % 3)]));
            edgesOfTriangle[f][std::size_t(k)] = e;
            trianglesOfEdge[std::size_t(e)].push_back(int(f));
        }
    for (std::size_t e = 0; e < mesh.edges.size(); ++e)
        for (int v : mesh.edges[e]) edgesOfVertex[std::size_t(v)].push_back(int(e));
    std::vector<int> count(mesh.edges.size()), degree(mesh.centres.size());
    for (std::size_t e = 0; e < mesh.edges.size(); ++e) count[e] = int(trianglesOfEdge[e].size());
    for (std::size_t v = 0; v < mesh.centres.size(); ++v) degree[v] = int(edgesOfVertex[v].size());
    std::vector<char> triangleAlive(mesh.triangles.size(), 1), edgeAlive(mesh.edges.size(), 1), vertexAlive(mesh.centres.size(), 1);
    const std::vector<int> originalCount = count;

    for (bool changed = true; changed;) {
        changed = false;
        // Patches: triangles joined across edges of exactly two triangles, so a patch ends at
        // its free edges and at the junction edges.
        std::vector<int> parent(mesh.triangles.size());
        for (std::size_t f = 0; f < parent.size(); ++f) parent[f] = int(f);
        auto root = [&](int f) {
            while (parent[std::size_t(f)] != f) f = parent[std::size_t(f)] = parent[std::size_t(parent[std::size_t(f)])];
            return f;
        };
        for (std::size_t e = 0; e < mesh.edges.size(); ++e) {
            if (!edgeAlive[e] || count[e] != 2) continue;
            int a = -1, b = -1;
            for (int f : trianglesOfEdge[e])
                if (triangleAlive[std::size_t(f)]) (a < 0 ? a : b) = f;
            parent[std::size_t(root(a))] = root(b);
        }
        std::vector<int> size(mesh.triangles.size(), 0);
        for (std::size_t f = 0; f < parent.size(); ++f)
            if (triangleAlive[f]) ++size[std::size_t(root(int(f)))];
        // A small patch that touches a junction edge is a fin; its triangles go through their
        // free edges while they have one (elementary collapses), in index order.
        std::vector<char> fin(mesh.triangles.size(), 0);
        for (std::size_t f = 0; f < parent.size(); ++f) {
            if (!triangleAlive[f] || size[std::size_t(root(int(f)))] > maxTriangles) continue;
            for (int e : edgesOfTriangle[f]) fin[std::size_t(root(int(f)))] |= count[std::size_t(e)] >= 3;
        }
        for (bool progress = true; progress;) {
            progress = false;
            for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
                if (!triangleAlive[f] || !fin[std::size_t(root(int(f)))]) continue;
                int freeEdge = -1;
                for (int e : edgesOfTriangle[f])
                    if (count[std::size_t(e)] == 1 && freeEdge < 0) freeEdge = e;
                if (freeEdge < 0) continue;
                triangleAlive[f] = 0;
                edgeAlive[std::size_t(freeEdge)] = 0;
                for (int e : edgesOfTriangle[f]) --count[std::size_t(e)];
                for (int v : mesh.edges[std::size_t(freeEdge)]) --degree[std::size_t(v)];
                ++stats.triangles, ++stats.edges;
                progress = changed = true;
            }
        }
        // The edges the fins leave in no triangle go with their free ends (not the curve-like
        // parts the mesh had).
        for (bool progress = true; progress;) {
            progress = false;
            for (std::size_t e = 0; e < mesh.edges.size(); ++e) {
                if (!edgeAlive[e] || count[e] != 0 || originalCount[e] == 0) continue;
                for (int k = 0; k < 2; ++k) {
                    const int v = mesh.edges[e][std::size_t(k)];
                    if (degree[std::size_t(v)] != 1) continue;
                    edgeAlive[e] = 0;
                    vertexAlive[std::size_t(v)] = 0;
                    --degree[std::size_t(v)], --degree[std::size_t(mesh.edges[e][std::size_t(1 - k)])];
                    ++stats.edges, ++stats.vertices;
                    progress = changed = true;
                    break;
                }
            }
        }
    }
    if (statistics) *statistics = stats;
    return compacted(mesh, vertexAlive, edgeAlive, triangleAlive);
}

MedialMesh buildPrunedMedialMesh(const Tessellation& foot, const MedialSpheres& spheres, MedialSide side, double pruneAngle,
                                 MedialMeshStatistics* statistics, MedialPruningStatistics* pruning,
                                 const ProgressCallback& progress, const CancelToken* cancel) {
    const MedialMesh full = buildMedialMesh(spheres, side, statistics, progress, cancel);
    if (!(pruneAngle > 0)) {
        if (pruning) *pruning = {};
        return full;
    }
    MedialPruningStatistics byAngle, fins;
    const MedialMesh pruned = pruneMedialMesh(full, medialAngles(full, foot, spheres, side), pruneAngle, &byAngle);
    MedialMesh out = removeFins(pruned, kFinTriangles, &fins);
    if (pruning) *pruning = {byAngle.triangles + fins.triangles, byAngle.edges + fins.edges, byAngle.vertices + fins.vertices};
    return out;
}

}  // namespace medialoop
