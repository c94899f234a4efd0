#include "medialoop/mesh/LoopLimitPoints.h"
#include "medialoop/base/Errors.h"

#include <tbb/parallel_for.h>

#include <cmath>
#include <map>
#include <utility>

namespace medialoop {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Loop's vertex weight beta(n).
double loopBeta(int n) {
    const double c = 3.0 / 8.0 + 0.25 * std::cos(2 * kPi / n);
    return (5.0 / 8.0 - c * c) / n;
}

// Per vertex, its neighbours in counter-clockwise order about the outward normal (the faces'
// orientation). Throws InputError where the one-ring is not a single closed fan.
std::vector<std::vector<int>> orderedOneRings(const TriMesh& m) {
    const int nv = int(m.points.size());
    std::vector<std::map<int, int>> next(nv);  // at v: neighbour a -> the neighbour after it
    for (const Tri& f : m.faces)
        for (int k = 0; k < 3; ++k) {
            const int v = f[k], a = f[(k + 1) % 3], b = f[(k + 2) % 3];
            if (!next[v].emplace(a, b).second) throw InputError("Loop reference: non-manifold edge at vertex " + std::to_string(v));
        }
    std::vector<std::vector<int>> rings(nv);
    for (int v = 0; v < nv; ++v) {
        if (next[v].empty()) throw InputError("Loop reference: vertex " + std::to_string(v) + " is in no face");
        const int first = next[v].begin()->first;
        int a = first;
        do {
            rings[v].push_back(a);
            auto it = next[v].find(a);
            if (it == next[v].end() || rings[v].size() > next[v].size())
                throw InputError("Loop reference: the one-ring of vertex " + std::to_string(v) + " is not closed");
            a = it->second;
        } while (a != first);
        if (rings[v].size() != next[v].size())
            throw InputError("Loop reference: vertex " + std::to_string(v) + " has more than one fan");
    }
    return rings;
}

}  // namespace

TriMesh loopSubdivideOnce(const TriMesh& c) {
    const int nv = int(c.points.size());
    std::map<std::pair<int, int>, int> edgeVertex;  // (min, max) -> new vertex index
    std::vector<std::array<int, 4>> edges;          // a, b, opposite c, opposite d (-1 unset)
    auto edgeOf = [&](int a, int b, int opposite) {
        const auto key = std::minmax(a, b);
        auto [it, fresh] = edgeVertex.emplace(key, nv + int(edges.size()));
        if (fresh) edges.push_back({key.first, key.second, opposite, -1});
        else edges[std::size_t(it->second - nv)][3] = opposite;
        return it->second;
    };
    TriMesh out;
    out.faces.reserve(4 * c.faces.size());
    for (const Tri& f : c.faces) {
        const int ab = edgeOf(f[0], f[1], f[2]), bc = edgeOf(f[1], f[2], f[0]), ca = edgeOf(f[2], f[0], f[1]);
        out.faces.push_back({f[0], ab, ca});
        out.faces.push_back({ab, f[1], bc});
        out.faces.push_back({ca, bc, f[2]});
        out.faces.push_back({ab, bc, ca});
    }
    for (const auto& e : edges)
        if (e[3] < 0) throw InputError("Loop reference: the control mesh has a boundary edge");
    const std::vector<std::vector<int>> rings = orderedOneRings(c);
    out.points.resize(std::size_t(nv) + edges.size());
    for (int v = 0; v < nv; ++v) {
        const int n = int(rings[v].size());
        const double beta = loopBeta(n);
        Vec3 sum = Vec3::Zero();
        for (int a : rings[v]) sum += c.points[a];
        out.points[v] = (1 - n * beta) * c.points[v] + beta * sum;
    }
    for (std::size_t i = 0; i < edges.size(); ++i) {
        const auto& e = edges[i];
        out.points[nv + i] = 0.375 * (c.points[e[0]] + c.points[e[1]]) + 0.125 * (c.points[e[2]] + c.points[e[3]]);
    }
    return out;
}

LoopLimitPoints loopLimitPoints(const TriMesh& control, long minPoints, const CancelToken* cancel) {
    LoopLimitPoints out;
    out.refined = control;
    while (long(out.refined.points.size()) < minPoints && out.refinements < 8) {
        if (cancel && cancel->cancelled()) throw Cancelled();
        out.refined = loopSubdivideOnce(out.refined);
        ++out.refinements;
    }
    const TriMesh& m = out.refined;
    const std::vector<std::vector<int>> rings = orderedOneRings(m);
    out.points.resize(m.points.size());
    out.normals.resize(m.points.size());
    tbb::parallel_for(std::size_t(0), m.points.size(), [&](std::size_t v) {
        const std::vector<int>& ring = rings[v];
        const int n = int(ring.size());
        // Limit position: the eigenvector of eigenvalue 1, chi = 1 / (n + 3 / (8 beta)).
        const double chi = 1.0 / (n + 3.0 / (8.0 * loopBeta(n)));
        Vec3 sum = Vec3::Zero(), t1 = Vec3::Zero(), t2 = Vec3::Zero();
        for (int i = 0; i < n; ++i) {
            const Vec3& p = m.points[ring[i]];
            sum += p;
            // Limit tangents: the left eigenvectors of the subdominant pair.
            t1 += std::cos(2 * kPi * i / n) * p;
            t2 += std::sin(2 * kPi * i / n) * p;
        }
        out.points[v] = (1 - n * chi) * m.points[v] + chi * sum;
        out.normals[v] = t1.cross(t2).normalized();
    });
    return out;
}

}  // namespace medialoop
