#include "medialoop/medial/MedialMeshSimplification.h"
#include "medialoop/base/Errors.h"
#include "medial/SlabPlanes.h"
#include "medial/TriangleCrossing.h"

#include <Eigen/Dense>

#include <algorithm>
#include <map>
#include <queue>
#include <set>
#include <tuple>
#include <unordered_map>

namespace medialoop {
namespace {

using Vec4 = Eigen::Vector4d;
using Mat4 = Eigen::Matrix4d;

// Sum of (q . s - h)^2 terms over spheres s = (c, r): s^T A s - 2 b^T s + c.
struct SphereQuadric {
    Mat4 a = Mat4::Zero();
    Vec4 b = Vec4::Zero();
    double c = 0;
    void addPlane(const Vec4& q, double h, double w) {
        a += w * q * q.transpose();
        b += w * h * q;
        c += w * h * h;
    }
    SphereQuadric& operator+=(const SphereQuadric& o) {
        a += o.a;
        b += o.b;
        c += o.c;
        return *this;
    }
    double operator()(const Vec4& s) const { return s.dot(a * s) - 2 * b.dot(s) + c; }
};

Vec4 sphereOf(const MedialMesh& m, int v) {
    const Vec3& c = m.centres[std::size_t(v)];
    return {c.x(), c.y(), c.z(), m.radii[std::size_t(v)]};
}

// Triangles by the cells of a uniform grid their bounding boxes overlap: the candidates a
// moved triangle may cross. A triangle is added again when it moves; entries of cells it left
// stay and only cost a test.
class TriangleGrid {
public:
    explicit TriangleGrid(double cell) : cell_(cell) {}
    void insert(int f, const Vec3& lo, const Vec3& hi) {
        forCells(lo, hi, [&](std::uint64_t key) { cells_[key].push_back(f); });
    }
    template <class F>
    void candidates(const Vec3& lo, const Vec3& hi, F&& f) const {
        forCells(lo, hi, [&](std::uint64_t key) {
            if (auto it = cells_.find(key); it != cells_.end())
                for (int t : it->second) f(t);
        });
    }

private:
    template <class F>
    void forCells(const Vec3& lo, const Vec3& hi, F&& f) const {
        const Eigen::Array3i a = (lo.array() / cell_).floor().cast<int>(), b = (hi.array() / cell_).floor().cast<int>();
        for (int i = a.x(); i <= b.x(); ++i)
            for (int j = a.y(); j <= b.y(); ++j)
                for (int k = a.z(); k <= b.z(); ++k)
                    f((std::uint64_t(std::uint32_t(i) & 0x1fffff) << 42) | (std::uint64_t(std::uint32_t(j) & 0x1fffff) << 21) |
                      std::uint64_t(std::uint32_t(k) & 0x1fffff));
    }
    double cell_;
    std::unordered_map<std::uint64_t, std::vector<int>> cells_;
};

struct Candidate {
    double cost;
    int a, b;
    unsigned versionA, versionB;
    bool operator<(const Candidate& o) const {  // the priority queue's top is the cheapest
        return std::tie(cost, a, b) > std::tie(o.cost, o.a, o.b);
    }
};

class Simplifier {
public:
    Simplifier(const MedialMesh& mesh, const MedialSimplificationOptions& o)
        : mesh_(mesh), sphere_(mesh.centres.size()), quadric_(mesh.centres.size()), neighbours_(mesh.centres.size()),
          trianglesOf_(mesh.centres.size()), version_(mesh.centres.size(), 0), alive_(mesh.centres.size(), 1),
          triangles_(mesh.triangles), triangleAlive_(mesh.triangles.size(), 1), mark_(mesh.triangles.size(), 0),
          grid_(gridCell(mesh)) {
        for (std::size_t v = 0; v < sphere_.size(); ++v) sphere_[v] = sphereOf(mesh, int(v));
        for (const auto& e : mesh.edges) {
            neighbours_[std::size_t(e[0])].insert(e[1]);
            neighbours_[std::size_t(e[1])].insert(e[0]);
        }
        std::map<std::array<int, 2>, int> trianglesAtEdge;
        for (std::size_t f = 0; f < triangles_.size(); ++f)
            for (int k = 0; k < 3; ++k) {
                trianglesOf_[std::size_t(triangles_[f][std::size_t(k)])].insert(int(f));
                ++trianglesAtEdge[edge(triangles_[f][std::size_t(k)], triangles_[f][std::size_t((k + 1) % 3)])];
            }
        for (std::size_t f = 0; f < triangles_.size(); ++f) {
            const Tri& t = triangles_[f];
            double w = 1;
            for (int k = 0; k < 3; ++k)
                if (trianglesAtEdge[edge(t[std::size_t(k)], t[std::size_t((k + 1) % 3)])] != 2) w = o.boundaryWeight;
            for (const SlabPlane& plane : slabPlanes(mesh, t)) {
                const Vec4 q(plane.normal.x(), plane.normal.y(), plane.normal.z(), 1.0);
                for (int v : t) quadric_[std::size_t(v)].addPlane(q, plane.offset, w);
            }
        }
        // |s - s0|^2 as four planes e_i . s = s0_i; the planes' terms are squared lengths too.
        for (std::size_t v = 0; v < sphere_.size(); ++v)
            for (int i = 0; i < 4; ++i) quadric_[v].addPlane(Vec4::Unit(i), sphere_[v][i], o.regularisation);
        for (std::size_t v = 0; v < sphere_.size(); ++v)
            for (int x : neighbours_[v])
                if (int(v) < x) push(int(v), x);
        aliveCount_ = int(sphere_.size());
        for (std::size_t f = 0; f < triangles_.size(); ++f) addToGrid(int(f));
    }

    MedialMesh run(int target, MedialSimplificationStatistics& stats, const CancelToken* cancel) {
        while (aliveCount_ > target && !queue_.empty()) {
            if (cancel && (stats.contractions & 255) == 0 && cancel->cancelled()) throw Cancelled();
            const Candidate c = queue_.top();
            queue_.pop();
            if (!alive_[std::size_t(c.a)] || !alive_[std::size_t(c.b)] || version_[std::size_t(c.a)] != c.versionA ||
                version_[std::size_t(c.b)] != c.versionB || !neighbours_[std::size_t(c.a)].count(c.b))
                continue;
            if (!linkCondition(c.a, c.b)) {
                ++stats.refusedByLink;
                continue;  // back in the queue when a contraction nearby changes either link
            }
            const Vec4 sphere = optimum(c.a, c.b).first;
            if (wouldCross(c.a, c.b, sphere)) {
                ++stats.refusedByCrossing;
                continue;  // as a refused link: retried when the neighbourhood changes
            }
            contract(c.a, c.b, sphere);
            ++stats.contractions;
        }
        stats.reachedTarget = aliveCount_ <= target;
        return result();
    }

private:
    static std::array<int, 2> edge(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

    // The optimal sphere of a contraction and its cost; an optimum with r <= 0 (the planes
    // pull through a point) falls back to the better end.
    std::pair<Vec4, double> optimum(int a, int b) const {
        SphereQuadric q = quadric_[std::size_t(a)];
        q += quadric_[std::size_t(b)];
        Vec4 s = q.a.ldlt().solve(q.b);
        if (!(s[3] > 0) || !s.allFinite()) s = q(sphere_[std::size_t(a)]) <= q(sphere_[std::size_t(b)]) ? sphere_[std::size_t(a)] : sphere_[std::size_t(b)];
        return {s, std::max(q(s), 0.0)};
    }

    void push(int a, int b) {
        if (a > b) std::swap(a, b);
        queue_.push({optimum(a, b).second, a, b, version_[std::size_t(a)], version_[std::size_t(b)]});
    }

    bool linkCondition(int a, int b) const {
        for (int x : neighbours_[std::size_t(a)]) {
            if (x == b || !neighbours_[std::size_t(b)].count(x)) continue;
            bool spans = false;
            for (int f : trianglesOf_[std::size_t(a)]) {
                const Tri& t = triangles_[std::size_t(f)];
                spans = spans || (std::count(t.begin(), t.end(), b) && std::count(t.begin(), t.end(), x));
            }
            if (!spans) return false;
        }
        std::set<std::array<int, 2>> opposite;
        for (int f : trianglesOf_[std::size_t(a)]) {
            const Tri& t = triangles_[std::size_t(f)];
            if (std::count(t.begin(), t.end(), b)) continue;
            std::array<int, 2> e{};
            int k = 0;
            for (int v : t)
                if (v != a) e[std::size_t(k++)] = v;
            opposite.insert(edge(e[0], e[1]));
        }
        for (int f : trianglesOf_[std::size_t(b)]) {
            const Tri& t = triangles_[std::size_t(f)];
            if (std::count(t.begin(), t.end(), a)) continue;
            std::array<int, 2> e{};
            int k = 0;
            for (int v : t)
                if (v != b) e[std::size_t(k++)] = v;
            if (opposite.count(edge(e[0], e[1]))) return false;
        }
        return true;
    }

    static double gridCell(const MedialMesh& m) {
        Eigen::AlignedBox3d box;
        for (const Vec3& c : m.centres) box.extend(c);
        return std::max(box.isEmpty() ? 1.0 : box.diagonal().norm(), 1e-300) / 48;
    }

    Vec3 at(int v) const { return sphere_[std::size_t(v)].head<3>(); }

    void addToGrid(int f) {
        const Tri& t = triangles_[std::size_t(f)];
        const Vec3 lo = at(t[0]).cwiseMin(at(t[1])).cwiseMin(at(t[2])), hi = at(t[0]).cwiseMax(at(t[1])).cwiseMax(at(t[2]));
        grid_.insert(f, lo, hi);
    }

    // Whether contracting B into A at SPHERE makes a triangle around A cross another.
    bool wouldCross(int a, int b, const Vec4& sphere) {
        const Vec3 moved = sphere.head<3>();
        auto pos = [&](int v) { return v == a || v == b ? moved : at(v); };
        std::vector<std::pair<Tri, int>> around;  // the triangles around A after the contraction
        std::set<int> touched;
        for (int v : {a, b})
            for (int f : trianglesOf_[std::size_t(v)]) {
                touched.insert(f);
                Tri t = triangles_[std::size_t(f)];
                if (std::count(t.begin(), t.end(), a) && std::count(t.begin(), t.end(), b)) continue;
                std::replace(t.begin(), t.end(), b, a);
                around.emplace_back(t, f);
            }
        auto corners = [&](const Tri& t) { return std::array<Vec3, 3>{pos(t[0]), pos(t[1]), pos(t[2])}; };
        for (std::size_t i = 0; i < around.size(); ++i) {
            const Tri& t = around[i].first;
            const auto ct = corners(t);
            for (std::size_t j = i + 1; j < around.size(); ++j)
                if (trianglesCross(t, ct, around[j].first, corners(around[j].first))) return true;
            ++stamp_;
            bool crosses = false;
            grid_.candidates(ct[0].cwiseMin(ct[1]).cwiseMin(ct[2]), ct[0].cwiseMax(ct[1]).cwiseMax(ct[2]), [&](int u) {
                if (crosses || !triangleAlive_[std::size_t(u)] || mark_[std::size_t(u)] == stamp_ || touched.count(u)) return;
                mark_[std::size_t(u)] = stamp_;
                const Tri& tu = triangles_[std::size_t(u)];
                crosses = trianglesCross(t, ct, tu, corners(tu));
            });
            if (crosses) return true;
        }
        return false;
    }

    // B goes into A, at SPHERE.
    void contract(int a, int b, const Vec4& sphere) {
        sphere_[std::size_t(a)] = sphere;
        quadric_[std::size_t(a)] += quadric_[std::size_t(b)];
        for (int f : std::vector<int>(trianglesOf_[std::size_t(b)].begin(), trianglesOf_[std::size_t(b)].end())) {
            Tri& t = triangles_[std::size_t(f)];
            if (std::count(t.begin(), t.end(), a)) {  // abx: becomes the edge ax, which is there
                triangleAlive_[std::size_t(f)] = 0;
                for (int v : t) trianglesOf_[std::size_t(v)].erase(f);
                continue;
            }
            std::replace(t.begin(), t.end(), b, a);
            std::sort(t.begin(), t.end());
            trianglesOf_[std::size_t(a)].insert(f);
        }
        trianglesOf_[std::size_t(b)].clear();
        for (int x : neighbours_[std::size_t(b)]) {
            neighbours_[std::size_t(x)].erase(b);
            if (x == a) continue;
            neighbours_[std::size_t(x)].insert(a);
            neighbours_[std::size_t(a)].insert(x);
        }
        neighbours_[std::size_t(b)].clear();
        alive_[std::size_t(b)] = 0;
        --aliveCount_;
        // A's edges cost anew; its neighbours' links changed, so their refused edges get
        // another chance.
        ++version_[std::size_t(a)];
        for (int x : neighbours_[std::size_t(a)]) ++version_[std::size_t(x)];
        for (int x : neighbours_[std::size_t(a)])
            for (int y : neighbours_[std::size_t(x)]) push(x, y);
        for (int f : trianglesOf_[std::size_t(a)]) addToGrid(f);
    }

    MedialMesh result() const {
        MedialMesh out;
        std::vector<int> index(sphere_.size(), -1);
        for (std::size_t v = 0; v < sphere_.size(); ++v) {
            if (!alive_[v]) continue;
            index[v] = int(out.centres.size());
            out.centres.push_back(sphere_[v].head<3>());
            out.radii.push_back(sphere_[v][3]);
            out.foot.push_back(mesh_.foot[v]);
            out.status.push_back(mesh_.status[v]);
        }
        for (std::size_t v = 0; v < sphere_.size(); ++v)
            for (int x : neighbours_[v])
                if (int(v) < x) out.edges.push_back(edge(index[v], index[std::size_t(x)]));
        for (std::size_t f = 0; f < triangles_.size(); ++f) {
            if (!triangleAlive_[f]) continue;
            Tri t = triangles_[f];
            for (int& v : t) v = index[std::size_t(v)];
            std::sort(t.begin(), t.end());
            out.triangles.push_back(t);
        }
        std::sort(out.edges.begin(), out.edges.end());
        std::sort(out.triangles.begin(), out.triangles.end());
        return out;
    }

    const MedialMesh& mesh_;
    std::vector<Vec4> sphere_;
    std::vector<SphereQuadric> quadric_;
    std::vector<std::set<int>> neighbours_;
    std::vector<std::set<int>> trianglesOf_;
    std::vector<unsigned> version_;
    std::vector<char> alive_;
    std::vector<Tri> triangles_;
    std::vector<char> triangleAlive_;
    std::vector<unsigned> mark_;  // wouldCross: triangles tested for the current one
    unsigned stamp_ = 0;
    TriangleGrid grid_;
    std::priority_queue<Candidate> queue_;
    int aliveCount_ = 0;
};

}  // namespace

MedialMesh simplifyMedialMesh(const MedialMesh& mesh, const MedialSimplificationOptions& options,
                              MedialSimplificationStatistics* statistics, const CancelToken* cancel) {
    if (!mesh.tetrahedra.empty())
        throw InputError("medial mesh simplification: the mesh has tetrahedra (a cavity the collapses kept)");
    MedialSimplificationStatistics stats;
    Simplifier s(mesh, options);
    MedialMesh out = s.run(std::max(1, options.targetVertices), stats, cancel);
    if (statistics) *statistics = stats;
    return out;
}

}  // namespace medialoop
