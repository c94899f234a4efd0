#pragma once
// Helpers shared by the tests: data paths, small closed meshes built in code, and an
// implementation of Loop subdivision and of the Loop limit-point mask that is independent
// of OpenSubdiv (the code under test evaluates the limit surface through OpenSubdiv's Bfr).
#include "medialoop/base/TriMesh.h"
#include "support/TestFiles.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace mltest {
using medialoop::Tri;
using medialoop::TriMesh;
using medialoop::Vec2;
using medialoop::Vec3;


// Loop's original vertex weight (also OpenSubdiv's Sdc::Scheme<SCHEME_LOOP>):
// beta(n) = (1/n) (5/8 - (3/8 + 1/4 cos(2 pi / n))^2).
inline double loopBeta(int n) {
    const double c = 3.0 / 8.0 + 0.25 * std::cos(2.0 * M_PI / n);
    return (5.0 / 8.0 - c * c) / n;
}

// Weight of each 1-ring neighbour in the limit-point mask, w = 1 / (n + 3 / (8 beta)); the
// vertex itself gets 1 - n w. (Valence 6: w = 1/12, vertex weight 1/2.)
inline double limitNeighbourWeight(int n) { return 1.0 / (n + 3.0 / (8.0 * loopBeta(n))); }

// Neighbour set of every vertex of a triangle mesh.
inline std::vector<std::vector<int>> vertexNeighbours(const TriMesh& m) {
    std::vector<std::set<int>> s(m.points.size());
    for (const Tri& f : m.faces)
        for (int i = 0; i < 3; ++i) {
            s[f[i]].insert(f[(i + 1) % 3]);
            s[f[i]].insert(f[(i + 2) % 3]);
        }
    std::vector<std::vector<int>> out(m.points.size());
    for (std::size_t v = 0; v < s.size(); ++v) out[v].assign(s[v].begin(), s[v].end());
    return out;
}

// Limit position of control vertex V of a closed mesh: the Loop limit-point mask.
inline Vec3 limitPoint(const TriMesh& m, const std::vector<std::vector<int>>& nbrs, int v) {
    const int n = int(nbrs[v].size());
    const double w = limitNeighbourWeight(n);
    Vec3 sum = Vec3::Zero();
    for (int j : nbrs[v]) sum += m.points[j];
    return (1.0 - n * w) * m.points[v] + w * sum;
}

inline std::vector<Vec3> limitPoints(const TriMesh& m) {
    const auto nbrs = vertexNeighbours(m);
    std::vector<Vec3> out(m.points.size());
    for (std::size_t v = 0; v < out.size(); ++v) out[v] = limitPoint(m, nbrs, int(v));
    return out;
}

// (u, v) of corner I of a patch and of the point at fraction T along edge J (corner J to
// corner J+1), in the convention of LimitSurface::evaluate.
inline Vec2 cornerUV(int i) { return i == 0 ? Vec2(0, 0) : (i == 1 ? Vec2(1, 0) : Vec2(0, 1)); }
inline Vec2 edgeUV(int j, double t) { return (1.0 - t) * cornerUV(j) + t * cornerUV((j + 1) % 3); }

// Where a vertex of a (repeatedly) refined mesh lies on the coarse limit surface.
struct CoarseParam {
    int patch = -1;
    Vec2 uv = Vec2::Zero();
};

// A mesh obtained by Loop subdivision of a coarse mesh, with the coarse parametrisation of
// each face corner, so that every refined vertex has a known (patch, u, v).
struct Refined {
    TriMesh mesh;
    std::vector<int> coarseFace;                // per face: the coarse face it lies in
    std::vector<std::array<Vec2, 3>> cornerUV;  // per face: (u, v) of its corners in that face
    std::vector<int> level0Vertex;              // per vertex: the coarse vertex it descends from, or -1
    std::vector<CoarseParam> vertexParam() const {
        std::vector<CoarseParam> out(mesh.points.size());
        for (std::size_t f = 0; f < mesh.faces.size(); ++f)
            for (int i = 0; i < 3; ++i) {
                CoarseParam& p = out[mesh.faces[f][i]];
                if (p.patch < 0) p = {coarseFace[f], cornerUV[f][i]};
            }
        return out;
    }
};

inline Refined unrefined(const TriMesh& m) {
    Refined r;
    r.mesh = m;
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
        r.coarseFace.push_back(int(f));
        r.cornerUV.push_back({cornerUV(0), cornerUV(1), cornerUV(2)});
    }
    r.level0Vertex.resize(m.points.size());
    for (std::size_t v = 0; v < m.points.size(); ++v) r.level0Vertex[v] = int(v);
    return r;
}

// One step of Loop subdivision of a closed triangle mesh, written from the textbook rules:
// edge point 3/8 (a + b) + 1/8 (c + d) for edge ab with opposite vertices c, d; vertex point
// (1 - n beta) p + beta * sum of the n neighbours. Face (a, b, c) becomes (a, ab, ca),
// (b, bc, ab), (c, ca, bc), (ab, bc, ca): orientation is preserved.
inline Refined loopStep(const Refined& in) {
    const TriMesh& m = in.mesh;
    const int V = int(m.points.size());
    const auto nbrs = vertexNeighbours(m);
    // Opposite vertices of each undirected edge.
    std::map<std::pair<int, int>, std::vector<int>> opposite;
    for (const Tri& f : m.faces)
        for (int i = 0; i < 3; ++i) {
            int a = f[i], b = f[(i + 1) % 3], c = f[(i + 2) % 3];
            opposite[std::minmax(a, b)].push_back(c);
        }
    Refined out;
    out.mesh.points.resize(V);
    for (int v = 0; v < V; ++v) {
        const int n = int(nbrs[v].size());
        const double beta = loopBeta(n);
        Vec3 sum = Vec3::Zero();
        for (int j : nbrs[v]) sum += m.points[j];
        out.mesh.points[v] = (1.0 - n * beta) * m.points[v] + beta * sum;
    }
    std::map<std::pair<int, int>, int> edgeVertex;
    for (const auto& [e, opp] : opposite) {
        if (opp.size() != 2) throw std::logic_error("loopStep needs a closed edge-manifold mesh");
        edgeVertex[e] = int(out.mesh.points.size());
        out.mesh.points.push_back(3.0 / 8.0 * (m.points[e.first] + m.points[e.second]) +
                                  1.0 / 8.0 * (m.points[opp[0]] + m.points[opp[1]]));
    }
    out.level0Vertex.assign(out.mesh.points.size(), -1);
    for (int v = 0; v < V; ++v) out.level0Vertex[v] = in.level0Vertex[v];
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
        const Tri& t = m.faces[f];
        const int a = t[0], b = t[1], c = t[2];
        const int ab = edgeVertex.at(std::minmax(a, b)), bc = edgeVertex.at(std::minmax(b, c)),
                  ca = edgeVertex.at(std::minmax(c, a));
        const auto& q = in.cornerUV[f];
        const Vec2 qab = 0.5 * (q[0] + q[1]), qbc = 0.5 * (q[1] + q[2]), qca = 0.5 * (q[2] + q[0]);
        const Tri children[4] = {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}};
        const std::array<Vec2, 3> childUV[4] = {{q[0], qab, qca}, {q[1], qbc, qab}, {q[2], qca, qbc}, {qab, qbc, qca}};
        for (int k = 0; k < 4; ++k) {
            out.mesh.faces.push_back(children[k]);
            out.coarseFace.push_back(in.coarseFace[f]);
            out.cornerUV.push_back(childUV[k]);
        }
    }
    return out;
}

// Closed bipyramid: N equator vertices (valence 4) and two apexes of valence N, with a
// deterministic jitter so that no symmetry hides an error.
inline TriMesh makeBipyramid(int n, unsigned seed = 1) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> jitter(-0.08, 0.08);
    TriMesh m;
    for (int i = 0; i < n; ++i) {
        double a = 2 * M_PI * i / n;
        m.points.emplace_back(std::cos(a) + jitter(rng), std::sin(a) + jitter(rng), jitter(rng));
    }
    m.points.emplace_back(jitter(rng), jitter(rng), 1.0 + jitter(rng));   // top, index n
    m.points.emplace_back(jitter(rng), jitter(rng), -1.0 + jitter(rng));  // bottom, index n+1
    for (int i = 0; i < n; ++i) {
        int j = (i + 1) % n;
        m.faces.push_back({i, j, n});
        m.faces.push_back({j, i, n + 1});
    }
    return m;
}

// Valence (number of incident faces) of every vertex.
inline std::vector<int> valences(const TriMesh& m) {
    std::vector<int> val(m.points.size(), 0);
    for (const Tri& f : m.faces)
        for (int v : f) ++val[v];
    return val;
}

// A test mesh with the name its failures report.
struct NamedMesh {
    std::string name;
    TriMesh mesh;
};

// Independent closed-manifold check: every undirected edge is used by exactly two
// triangles, once in each direction. Returns the number of offending edges.
inline int badEdgeCount(const std::vector<Tri>& tris) {
    std::map<std::pair<int, int>, int> directed;
    for (const Tri& t : tris)
        for (int i = 0; i < 3; ++i) ++directed[{t[i], t[(i + 1) % 3]}];
    int bad = 0;
    for (const auto& [e, n] : directed) {
        auto it = directed.find({e.second, e.first});
        if (n != 1 || it == directed.end() || it->second != 1) ++bad;
    }
    return bad;
}

inline int undirectedEdgeCount(const TriMesh& m) {
    std::set<std::pair<int, int>> edges;
    for (const Tri& f : m.faces)
        for (int i = 0; i < 3; ++i) edges.insert(std::minmax(f[i], f[(i + 1) % 3]));
    return int(edges.size());
}

}  // namespace mltest
