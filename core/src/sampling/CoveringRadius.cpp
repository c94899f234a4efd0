#include "medialoop/sampling/CoveringRadius.h"
#include "medialoop/surface/Tessellation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace medialoop {
namespace {

struct Cell {
    std::array<Vec2, 3> uv;
    std::array<Vec3, 3> p;
    std::array<double, 3> f;
    int depth;
};

}  // namespace

double triangleCoveringRadius(const Vec3& p0, const Vec3& p1, const Vec3& p2) {
    const Vec3 P[3] = {p0, p1, p2};
    auto nearest = [&](const Vec3& x) {
        return std::min({(x - P[0]).norm(), (x - P[1]).norm(), (x - P[2]).norm()});
    };
    const Vec3 a = p0 - p2, b = p1 - p2, axb = a.cross(b);
    const double longest = std::max({a.norm(), b.norm(), (p1 - p0).norm()});
    if (!(axb.squaredNorm() > 1e-24 * std::pow(longest, 4))) return 0.5 * longest;  // (nearly) collinear
    // Candidates: the polygon vertices of the Voronoi cells clipped to the triangle, i.e. the
    // circumcentre when inside and where each perpendicular bisector crosses each edge.
    double r = 0;
    const Vec3 cc = p2 + (a.squaredNorm() * b - b.squaredNorm() * a).cross(axb) / (2 * axb.squaredNorm());
    {
        // Barycentric coordinates of cc (it lies in the triangle's plane).
        const Vec3 d = cc - p2;
        const double A = a.dot(a), B = a.dot(b), C = b.dot(b), da = d.dot(a), db = d.dot(b);
        const double den = A * C - B * B;
        const double s = (C * da - B * db) / den, t = (A * db - B * da) / den;
        if (s >= 0 && t >= 0 && s + t <= 1) r = std::max(r, nearest(cc));
    }
    for (int i = 0; i < 3; ++i) {
        const Vec3 n = P[(i + 1) % 3] - P[i], m = 0.5 * (P[i] + P[(i + 1) % 3]);
        for (int e = 0; e < 3; ++e) {
            const Vec3 e0 = P[e], e1 = P[(e + 1) % 3];
            const double den = (e1 - e0).dot(n);
            if (den == 0) continue;
            const double t = (m - e0).dot(n) / den;
            if (t >= 0 && t <= 1) r = std::max(r, nearest(e0 + t * (e1 - e0)));
        }
    }
    // Round-off: never below the exact value by more than a relative hair.
    return r * (1 + 1e-12);
}

CertifiedMax certifiedMaximum(const LimitSurface& s, int patch, const Vec2& a, const Vec2& b, const Vec2& c,
                              const std::function<double(const Vec3&)>& f, double lipschitz, double threshold,
                              const CertifiedMaxOptions& o) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    CertifiedMax out;
    out.lower = -inf;
    out.upper = -inf;
    auto at = [&](const Vec2& uv) { return s.position(patch, uv.x(), uv.y()); };
    auto value = [&](const Vec3& p) {
        ++out.evaluations;
        const double v = f(p);
        out.lower = std::max(out.lower, v);
        return v;
    };
    auto stopped = [&] {
        out.upper = inf;
        return out;
    };

    std::vector<Vec2> st;
    std::vector<Tri> tris;
    tessellateDomain(std::max(1, o.level), st, tris);
    std::vector<Vec2> uv(st.size());
    std::vector<Vec3> P(st.size());
    std::vector<double> F(st.size());
    for (std::size_t i = 0; i < st.size(); ++i) {
        uv[i] = a + st[i].x() * (b - a) + st[i].y() * (c - a);
        P[i] = at(uv[i]);
        F[i] = value(P[i]);
    }
    if (out.lower >= threshold) return stopped();  // a sample already fails: no bound needed

    std::vector<Cell> work;
    for (const Tri& t : tris)
        work.push_back({{uv[t[0]], uv[t[1]], uv[t[2]]}, {P[t[0]], P[t[1]], P[t[2]]}, {F[t[0]], F[t[1]], F[t[2]]}, 0});
    while (!work.empty()) {
        const Cell cell = work.back();
        work.pop_back();
        // The surface over the cell is within sigma of the flat triangle at the same (u, v)
        // (probed at the edge midpoints and the centroid, doubled for what the probes miss).
        std::array<Vec2, 3> mid;
        std::array<Vec3, 3> midP;
        double sag = 0;
        for (int i = 0; i < 3; ++i) {
            mid[i] = 0.5 * (cell.uv[i] + cell.uv[(i + 1) % 3]);
            midP[i] = at(mid[i]);
            sag = std::max(sag, (midP[i] - 0.5 * (cell.p[i] + cell.p[(i + 1) % 3])).norm());
        }
        const Vec2 centroid = (cell.uv[0] + cell.uv[1] + cell.uv[2]) / 3;
        sag = std::max(sag, (at(centroid) - (cell.p[0] + cell.p[1] + cell.p[2]) / 3).norm());
        const double sigma = 2 * sag + o.pad;
        const double R = triangleCoveringRadius(cell.p[0], cell.p[1], cell.p[2]);
        const double bound = std::max({cell.f[0], cell.f[1], cell.f[2]}) + lipschitz * (R + sigma);
        if (bound < threshold) {
            out.upper = std::max(out.upper, bound);
            continue;
        }
        if (cell.depth >= o.refine) return stopped();  // undecided: the caller treats it as failing
        std::array<double, 3> mf;
        for (int i = 0; i < 3; ++i) mf[i] = value(midP[i]);
        if (out.lower >= threshold) return stopped();
        const int d = cell.depth + 1;
        // Children: corner i with the midpoints of its two edges (i and i-1), and the middle one.
        for (int i = 0; i < 3; ++i) {
            const int j = (i + 2) % 3;
            work.push_back({{cell.uv[i], mid[i], mid[j]}, {cell.p[i], midP[i], midP[j]}, {cell.f[i], mf[i], mf[j]}, d});
        }
        work.push_back({mid, midP, mf, d});
    }
    return out;
}

double coveringRadius(const LimitSurface& s, int patch, const Vec2& a, const Vec2& b, const Vec2& c,
                      const CertifiedMaxOptions& o) {
    const Vec3 A[3] = {s.position(patch, a.x(), a.y()), s.position(patch, b.x(), b.y()), s.position(patch, c.x(), c.y())};
    auto dist = [&](const Vec3& p) { return std::min({(p - A[0]).norm(), (p - A[1]).norm(), (p - A[2]).norm()}); };
    return certifiedMaximum(s, patch, a, b, c, dist, 1.0, std::numeric_limits<double>::infinity(), o).upper;
}

bool epsCovered(const LimitSurface& s, const LfsOracle& lfs, int patch, const Vec2& a, const Vec2& b, const Vec2& c,
                double eps, const CertifiedMaxOptions& o, CertifiedMax* detail) {
    const Vec3 A[3] = {s.position(patch, a.x(), a.y()), s.position(patch, b.x(), b.y()), s.position(patch, c.x(), c.y())};
    // G(p) = d(p, A) - eps lfs(p): d(., A) and the oracle (a distance to the MA soups) are both
    // 1-Lipschitz, so G is (1 + eps)-Lipschitz, hence 2-Lipschitz for eps <= 1. The constant 2
    // keeps the test monotone in eps (G only grows as eps shrinks, so does every cell bound):
    // the samplings stay nested. G < 0 on S(T) is d(p, Q) <= d(p, A) < eps lfs(p).
    auto G = [&](const Vec3& p) {
        return std::min({(p - A[0]).norm(), (p - A[1]).norm(), (p - A[2]).norm()}) - eps * lfs.lfs(p);
    };
    const CertifiedMax m = certifiedMaximum(s, patch, a, b, c, G, 2.0, 0.0, o);
    if (detail) *detail = m;
    return m.upper < 0;
}

}  // namespace medialoop
