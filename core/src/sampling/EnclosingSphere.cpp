#include "medialoop/sampling/EnclosingSphere.h"
#include "medialoop/surface/Tessellation.h"

#include <boost/math/tools/minima.hpp>
#include <Eigen/Dense>

#include <algorithm>
#include <limits>

namespace medialoop {
namespace {

struct Domain {
    Vec2 a, ab, ac;  // uv = a + s ab + t ac, (s, t) in T
    Vec2 uv(const Vec2& st) const { return a + st.x() * ab + st.y() * ac; }
};

// Squared distance to C0 and its derivatives in (s, t).
struct Farness {
    double g;
    Vec2 grad;
    Eigen::Matrix2d H;
};

Farness farness(const LimitSurface& s, int patch, const Domain& d, const Vec2& st, const Vec3& c0) {
    const Vec2 uv = d.uv(st);
    const SurfacePoint sp = s.evaluate(patch, uv.x(), uv.y());
    const Vec3 Ss = sp.du * d.ab.x() + sp.dv * d.ab.y();
    const Vec3 St = sp.du * d.ac.x() + sp.dv * d.ac.y();
    auto second = [&](const Vec2& x, const Vec2& y) {
        return Vec3(sp.duu * x.x() * y.x() + sp.duv * (x.x() * y.y() + x.y() * y.x()) + sp.dvv * x.y() * y.y());
    };
    const Vec3 r = sp.p - c0;
    Farness f;
    f.g = r.squaredNorm();
    f.grad = Vec2(2 * r.dot(Ss), 2 * r.dot(St));
    f.H(0, 0) = 2 * (Ss.dot(Ss) + r.dot(second(d.ab, d.ab)));
    f.H(0, 1) = f.H(1, 0) = 2 * (Ss.dot(St) + r.dot(second(d.ab, d.ac)));
    f.H(1, 1) = 2 * (St.dot(St) + r.dot(second(d.ac, d.ac)));
    return f;
}

bool inT(const Vec2& x) { return x.x() >= 0 && x.y() >= 0 && x.x() + x.y() <= 1; }

Vec2 projectToT(Vec2 x) {
    x = x.cwiseMax(0.0);
    if (x.x() + x.y() > 1) x /= x.x() + x.y();
    return x;
}

}  // namespace

EnclosingSphere enclosingSphere(const LimitSurface& surface, int patch, const Vec2& a, const Vec2& b, const Vec2& c,
                                int level, double tauMesh) {
    const Domain dom{a, b - a, c - a};
    std::vector<Vec2> st;
    std::vector<Tri> tris;
    tessellateDomain(std::max(1, level), st, tris);
    std::vector<Vec3> P(st.size());
    for (std::size_t i = 0; i < st.size(); ++i) {
        const Vec2 uv = dom.uv(st[i]);
        P[i] = surface.position(patch, uv.x(), uv.y());
    }
    // Centre: the sample whose farthest sample is nearest (1-centre of the samples).
    int best = 0;
    double bestFar = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < P.size(); ++i) {
        double far = 0;
        for (std::size_t j = 0; j < P.size() && far < bestFar; ++j) far = std::max(far, (P[i] - P[j]).squaredNorm());
        if (far < bestFar) {
            bestFar = far;
            best = int(i);
        }
    }
    EnclosingSphere out;
    out.centreUV = dom.uv(st[best]);
    out.centre = P[best];
    const Vec3 c0 = out.centre;
    int far = 0;
    double farD = 0;
    for (std::size_t j = 0; j < P.size(); ++j)
        if ((P[j] - c0).squaredNorm() > farD) {
            farD = (P[j] - c0).squaredNorm();
            far = int(j);
        }
    double r2 = farD;

    // 2D Newton ascent on the interior from the farthest sample.
    Vec2 x = st[far];
    Farness f = farness(surface, patch, dom, x, c0);
    for (int it = 0; it < 100; ++it) {
        Vec2 step;
        if (f.H.determinant() > 0 && f.H(0, 0) < 0) step = -f.H.inverse() * f.grad;  // concave: Newton
        else step = f.grad.norm() > 0 ? Vec2(f.grad / f.grad.norm() * 0.5 / std::max(1, level)) : Vec2::Zero();
        Vec2 y = x + step;
        if (!inT(y)) y = projectToT(y);
        Farness g = farness(surface, patch, dom, y, c0);
        if (!(g.g > f.g)) break;
        const bool small = (y - x).norm() < 1e-12;
        x = y;
        f = g;
        if (small) break;
    }
    r2 = std::max(r2, f.g);

    // 1D maximisation on each edge of the sub-triangle, bracketed around its farthest sample.
    const Vec2 corners[3] = {Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)};
    const int n = std::max(2, 2 * level);
    for (int e = 0; e < 3; ++e) {
        const Vec2 A = corners[e], B = corners[(e + 1) % 3];
        auto negDist = [&](double t) {
            const Vec2 uv = dom.uv(A + t * (B - A));
            return -(surface.position(patch, uv.x(), uv.y()) - c0).squaredNorm();
        };
        int bi = 0;
        double bv = 0;
        for (int i = 0; i <= n; ++i) {
            const double v = -negDist(double(i) / n);
            if (v > bv) bv = v, bi = i;
        }
        const double lo = std::max(0.0, double(bi - 1) / n), hi = std::min(1.0, double(bi + 1) / n);
        auto [t, v] = boost::math::tools::brent_find_minima(negDist, lo, hi, 40);
        (void)t;
        r2 = std::max({r2, bv, -v});
    }
    // A hair of slack so that round-off never leaves the farthest point outside.
    out.radius = std::sqrt(r2) * (1 + 1e-9) + tauMesh;
    return out;
}

}  // namespace medialoop
