#include "medialoop/mesh/MeshValidation.h"
#include "medialoop/base/Geometry.h"
#include "medialoop/base/Errors.h"

#include <algorithm>
#include <cstdio>
#include <tuple>
#include <cmath>
#include <numeric>
#include <set>
#include <unordered_map>

namespace medialoop {
namespace {

std::string edgeName(int a, int b) {
    return "vertices " + std::to_string(std::min(a, b)) + "-" + std::to_string(std::max(a, b));
}


[[noreturn]] void fail(const std::string& what, std::size_t count, const std::string& unit,
                       const std::string& first) {
    throw InputError(what + ": " + std::to_string(count) + " " + unit + " (first: " + first + ")");
}

double signedVolume(const TriMesh& m) {
    double v = 0.0;
    for (const Tri& f : m.faces) v += m.points[f[0]].dot(m.points[f[1]].cross(m.points[f[2]]));
    return v / 6.0;
}

struct UnionFind {
    std::vector<int> parent;
    explicit UnionFind(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
    int find(int x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    }
    void unite(int a, int b) { parent[find(a)] = find(b); }
};

// Returns "" or a description of the first topological problem (closedness, edge
// manifoldness, orientation, vertex manifoldness), matching the validator's messages.
std::string topologyProblem(const TriMesh& m) {
    // Directed half-edge counts and undirected edge use.
    std::unordered_map<std::uint64_t, int> edgeUse;
    std::unordered_map<std::uint64_t, int> directedUse;  // key (a,b) ordered as stored
    edgeUse.reserve(m.faces.size() * 3);
    directedUse.reserve(m.faces.size() * 3);
    for (const Tri& f : m.faces)
        for (int i = 0; i < 3; ++i) {
            int a = f[i], b = f[(i + 1) % 3];
            ++edgeUse[edgeKey(a, b)];
            ++directedUse[(std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b)];
        }
    auto firstEdge = [&](auto pred, std::size_t& count) {
        count = 0;
        std::uint64_t first = ~0ull;
        for (const Tri& f : m.faces)
            for (int i = 0; i < 3; ++i) {
                std::uint64_t k = edgeKey(f[i], f[(i + 1) % 3]);
                if (pred(k)) {
                    if (first == ~0ull) first = k;
                }
            }
        for (auto& [k, n] : edgeUse)
            if (pred(k)) ++count;
        return first;
    };
    std::size_t count = 0;
    std::uint64_t first = firstEdge([&](std::uint64_t k) { return edgeUse[k] == 1; }, count);
    if (count)
        return "open mesh: " + std::to_string(count) + " border edges (first: " +
               edgeName(int(first >> 32), int(first & 0xffffffffu)) + ")";
    first = firstEdge([&](std::uint64_t k) { return edgeUse[k] > 2; }, count);
    if (count)
        return "non-manifold mesh: " + std::to_string(count) + " edges shared by more than two faces (first: " +
               edgeName(int(first >> 32), int(first & 0xffffffffu)) + ")";
    count = 0;
    std::uint64_t firstBad = ~0ull;
    for (const Tri& f : m.faces)
        for (int i = 0; i < 3; ++i) {
            int a = f[i], b = f[(i + 1) % 3];
            if (directedUse[(std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b)] > 1) {
                ++count;
                if (firstBad == ~0ull) firstBad = edgeKey(a, b);
            }
        }
    if (count)
        return "inconsistently oriented mesh: " + std::to_string(count / 2) +
               " edges traversed twice in the same direction (first: " +
               edgeName(int(firstBad >> 32), int(firstBad & 0xffffffffu)) + ")";

    // Vertex manifoldness: the faces around a vertex must form a single fan. With a closed,
    // edge-manifold mesh each vertex's link is a union of cycles; count faces reachable
    // from one incident face by walking across edges at that vertex.
    const int nv = int(m.points.size());
    std::vector<std::vector<int>> vertexFaces(nv);
    for (int f = 0; f < int(m.faces.size()); ++f)
        for (int v : m.faces[f]) vertexFaces[v].push_back(f);
    std::size_t badVertices = 0;
    int firstVertex = -1;
    for (int v = 0; v < nv; ++v) {
        const auto& fs = vertexFaces[v];
        if (fs.empty()) continue;
        // next(face) = the face across the edge (v, "outgoing" neighbour) in the fan.
        std::unordered_map<int, int> faceByPrev;  // vertex before v in a face -> face
        for (int f : fs) {
            const Tri& t = m.faces[f];
            int i = int(std::find(t.begin(), t.end(), v) - t.begin());
            faceByPrev[t[(i + 2) % 3]] = f;
        }
        int start = fs.front(), f = start, steps = 0;
        do {
            const Tri& t = m.faces[f];
            int i = int(std::find(t.begin(), t.end(), v) - t.begin());
            auto it = faceByPrev.find(t[(i + 1) % 3]);
            if (it == faceByPrev.end()) break;
            f = it->second;
            ++steps;
        } while (f != start && steps <= int(fs.size()));
        if (steps != int(fs.size())) {
            ++badVertices;
            if (firstVertex < 0) firstVertex = v;
        }
    }
    if (badVertices)
        return "non-manifold mesh: " + std::to_string(badVertices) +
               " vertices whose faces form more than one fan (first: vertex " + std::to_string(firstVertex) + ")";
    return "";
}

}  // namespace

std::string checkClosedManifold(const TriMesh& mesh) { return topologyProblem(mesh); }

MeshStatistics computeStatistics(const TriMesh& m) {
    MeshStatistics s;
    s.vertices = int(m.points.size());
    s.faces = int(m.faces.size());
    s.edges = s.faces * 3 / 2;
    s.genus = (2 - (s.vertices - s.edges + s.faces)) / 2;
    std::vector<int> valence(m.points.size(), 0);
    for (const Tri& f : m.faces)
        for (int v : f) ++valence[v];  // closed mesh: faces around v == edges at v
    for (int val : valence) {
        ++s.valenceHistogram[val];
        if (val != 6) ++s.extraordinaryVertices;
    }
    s.diameter = boundingBoxDiameter(m.points);
    s.signedVolume = signedVolume(m);
    return s;
}

ValidatedMesh validateControlMesh(const PolygonSoup& soup) {
    if (soup.polygons.empty()) throw InputError("empty mesh: no faces");
    {
        std::size_t bad = 0;
        int first = -1;
        for (std::size_t i = 0; i < soup.points.size(); ++i)
            if (!soup.points[i].allFinite()) {
                ++bad;
                if (first < 0) first = int(i);
            }
        if (bad) fail("non-finite coordinates", bad, "vertices", "vertex " + std::to_string(first));
    }
    {
        std::size_t bad = 0;
        int first = -1;
        for (std::size_t f = 0; f < soup.polygons.size(); ++f)
            if (soup.polygons[f].size() != 3) {
                ++bad;
                if (first < 0) first = int(f);
            }
        if (bad)
            fail("non-triangle faces", bad, "faces",
                 "face " + std::to_string(first) + " with " + std::to_string(soup.polygons[first].size()) + " vertices");
    }
    ValidatedMesh out;
    TriMesh& m = out.mesh;
    for (const auto& poly : soup.polygons)
        for (int v : poly)
            if (v < 0 || v >= int(soup.points.size()))
                throw InputError("corrupt mesh: a face references vertex " + std::to_string(v) + " of " +
                                 std::to_string(soup.points.size()));
    // Drop vertices no face uses; they carry no surface and would confuse the refiner.
    std::vector<int> remap(soup.points.size(), -1);
    for (const auto& poly : soup.polygons)
        for (int v : poly) remap[v] = 0;
    int unused = 0;
    for (std::size_t i = 0; i < remap.size(); ++i) {
        if (remap[i] < 0) {
            ++unused;
            continue;
        }
        remap[i] = int(m.points.size());
        m.points.push_back(soup.points[i]);
    }
    if (unused) out.warnings.push_back("dropped " + std::to_string(unused) + " vertices not used by any face");
    for (const auto& poly : soup.polygons) m.faces.push_back({remap[poly[0]], remap[poly[1]], remap[poly[2]]});

    const double D = boundingBoxDiameter(m.points);
    {
        // Every tolerance is relative to D, and squared distances and volumes (D^2, D^3) must stay
        // far inside double range: beyond these bounds the geometry overflows or underflows.
        double extent = 0;
        for (const Vec3& p : m.points) extent = std::max(extent, p.cwiseAbs().maxCoeff());
        if (!(D >= kMinDiameter && D <= kMaxDiameter && extent <= kMaxDiameter)) {
            char msg[200];
            std::snprintf(msg, sizeof msg,
                          "coordinates out of the supported range: bounding-box diameter %.3g, largest |coordinate| "
                          "%.3g (supported: %g to %g; rescale the mesh)",
                          D, extent, kMinDiameter, kMaxDiameter);
            throw InputError(msg);
        }
    }
    {
        // Distinct vertices at one position make faces that meet in a point the topology does not
        // know about: the limit surface pinches there and the sphere search cannot converge.
        std::vector<int> order(m.points.size());
        std::iota(order.begin(), order.end(), 0);
        auto less = [&](int a, int b) {
            const Vec3 &p = m.points[a], &q = m.points[b];
            return std::tie(p.x(), p.y(), p.z()) < std::tie(q.x(), q.y(), q.z());
        };
        std::sort(order.begin(), order.end(), less);
        std::size_t bad = 0;
        std::pair<int, int> first{-1, -1};
        for (std::size_t i = 1; i < order.size(); ++i)
            if (m.points[order[i]] == m.points[order[i - 1]]) {
                ++bad;
                if (first.first < 0) first = std::minmax(order[i - 1], order[i]);
            }
        if (bad)
            fail("coincident vertices", bad, "vertices share a position with another",
                 "vertices " + std::to_string(first.first) + " and " + std::to_string(first.second));
    }
    {
        std::size_t bad = 0;
        int first = -1;
        const double areaTol = 1e-14 * D * D;
        for (std::size_t f = 0; f < m.faces.size(); ++f) {
            const Tri& t = m.faces[f];
            double area2 = (m.points[t[1]] - m.points[t[0]]).cross(m.points[t[2]] - m.points[t[0]]).norm();
            if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || !(area2 > areaTol)) {
                ++bad;
                if (first < 0) first = int(f);
            }
        }
        if (bad) fail("degenerate mesh", bad, "zero-area faces", "face " + std::to_string(first));
    }
    {
        std::set<Tri> seen;
        std::size_t bad = 0;
        int first = -1;
        for (std::size_t f = 0; f < m.faces.size(); ++f) {
            Tri t = m.faces[f];
            std::sort(t.begin(), t.end());
            if (!seen.insert(t).second) {
                ++bad;
                if (first < 0) first = int(f);
            }
        }
        if (bad) fail("duplicate faces", bad, "faces", "face " + std::to_string(first));
    }
    if (m.faces.size() < 4)
        throw InputError("too few faces: " + std::to_string(m.faces.size()) + " (a closed mesh needs at least 4)");
    if (std::string problem = topologyProblem(m); !problem.empty()) throw InputError(problem);
    {
        UnionFind uf(int(m.points.size()));
        for (const Tri& t : m.faces) {
            uf.unite(t[0], t[1]);
            uf.unite(t[1], t[2]);
        }
        std::set<int> roots;
        for (int v = 0; v < int(m.points.size()); ++v) roots.insert(uf.find(v));
        if (roots.size() > 1) {
            int firstOther = -1;
            for (int v = 0; v < int(m.points.size()) && firstOther < 0; ++v)
                if (uf.find(v) != uf.find(0)) firstOther = v;
            fail("disconnected mesh", roots.size(), "connected components",
                 "vertex " + std::to_string(firstOther) + " is not connected to vertex 0");
        }
    }
    out.stats = computeStatistics(m);
    {
        int worst = 0, at = -1;
        const std::vector<int> valence = vertexValences(m);
        for (int v = 0; v < int(valence.size()); ++v)
            if (valence[v] > worst) worst = valence[v], at = v;
        if (worst > kMaxValence)
            throw InputError("vertex valence " + std::to_string(worst) + " exceeds the supported maximum " +
                             std::to_string(kMaxValence) + " (vertex " + std::to_string(at) +
                             "); remesh around it or split its fan");
    }
    if (!(std::abs(out.stats.signedVolume) > 1e-12 * D * D * D))
        throw InputError("zero-volume mesh: signed volume " + std::to_string(out.stats.signedVolume) +
                         " (a closed surface must enclose a volume; is it flat or folded onto itself?)");
    if (out.stats.signedVolume < 0) {
        for (Tri& t : m.faces) std::swap(t[1], t[2]);
        out.stats.signedVolume = -out.stats.signedVolume;
        out.warnings.push_back("faces were oriented inwards (negative signed volume): flipped all faces");
    }
    return out;
}

ValidatedMesh loadControlMesh(const std::string& path) { return validateControlMesh(readPolygonSoup(path)); }

}  // namespace medialoop
