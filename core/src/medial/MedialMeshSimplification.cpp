#include "medialoop/medial/MedialMeshSimplification.h"
#include "medialoop/base/Errors.h"

#include <Eigen/Dense>

#include <algorithm>
#include <map>
#include <queue>
#include <set>
#include <tuple>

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

// The slab's two planes tangent to the spheres of triangle T from inside: unit n and h with
// n . c_i + r_i = h, as (n, 1) and h. None when a sphere holds the others' tangent cone.
std::vector<std::pair<Vec4, double>> tangentPlanes(const MedialMesh& m, const Tri& t) {
    const Vec3 c0 = m.centres[std::size_t(t[0])];
    const double r0 = m.radii[std::size_t(t[0])];
    const Vec3 e1 = m.centres[std::size_t(t[1])] - c0, e2 = m.centres[std::size_t(t[2])] - c0;
    const Vec3 normal = e1.cross(e2);
    if (!(normal.norm() > 1e-14 * e1.squaredNorm())) return {};
    Eigen::Matrix2d g;
    g << e1.dot(e1), e1.dot(e2), e1.dot(e2), e2.dot(e2);
    const Eigen::Vector2d xy = g.ldlt().solve(Eigen::Vector2d(r0 - m.radii[std::size_t(t[1])], r0 - m.radii[std::size_t(t[2])]));
    const Vec3 inPlane = xy.x() * e1 + xy.y() * e2;
    const double across2 = 1 - inPlane.squaredNorm();
    if (!(across2 > 0)) return {};
    std::vector<std::pair<Vec4, double>> planes;
    for (double sign : {1.0, -1.0}) {
        const Vec3 n = inPlane + sign * std::sqrt(across2) * normal.normalized();
        planes.emplace_back(Vec4(n.x(), n.y(), n.z(), 1.0), n.dot(c0) + r0);
    }
    return planes;
}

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
          triangles_(mesh.triangles), triangleAlive_(mesh.triangles.size(), 1) {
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
            for (const auto& [q, h] : tangentPlanes(mesh, t))
                for (int v : t) quadric_[std::size_t(v)].addPlane(q, h, w);
        }
        // |s - s0|^2 as four planes e_i . s = s0_i; the planes' terms are squared lengths too.
        for (std::size_t v = 0; v < sphere_.size(); ++v)
            for (int i = 0; i < 4; ++i) quadric_[v].addPlane(Vec4::Unit(i), sphere_[v][i], o.regularisation);
        for (std::size_t v = 0; v < sphere_.size(); ++v)
            for (int x : neighbours_[v])
                if (int(v) < x) push(int(v), x);
        aliveCount_ = int(sphere_.size());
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
            contract(c.a, c.b);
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

    // B goes into A.
    void contract(int a, int b) {
        sphere_[std::size_t(a)] = optimum(a, b).first;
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
