#include "medialoop/PatchClosestPoint.h"

#include <boost/math/tools/minima.hpp>
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace medialoop {

const char* toString(ClosestPointStop s) {
    switch (s) {
        case ClosestPointStop::Converged: return "converged";
        case ClosestPointStop::Boundary: return "boundary";
        case ClosestPointStop::Stalled: return "stalled";
        case ClosestPointStop::NoImprovement: return "no-improvement";
        case ClosestPointStop::IterationCap: return "iteration-cap";
        case ClosestPointStop::EarlyExit: return "early-exit";
    }
    return "?";
}

namespace {

using Mat2 = Eigen::Matrix2d;

bool insideT(const Vec2& x) { return x.x() >= 0 && x.y() >= 0 && x.x() + x.y() <= 1; }

// Point of segment [a, b] (a inside T) where it leaves T.
Vec2 clipToT(const Vec2& a, const Vec2& b) {
    const Vec2 d = b - a;
    double s = 1.0;
    if (d.x() < 0) s = std::min(s, -a.x() / d.x());
    if (d.y() < 0) s = std::min(s, -a.y() / d.y());
    if (d.x() + d.y() > 0) s = std::min(s, (1 - a.x() - a.y()) / (d.x() + d.y()));
    Vec2 c = a + std::max(0.0, s) * d;
    c.x() = std::max(0.0, c.x());
    c.y() = std::max(0.0, c.y());
    if (c.x() + c.y() > 1) c /= (c.x() + c.y());
    return c;
}

// Start value: q projected onto the grid triangles around the nearest grid sample.
Vec2 startValue(const PatchSampleGrid& g, int patch, const Vec3& q, double tauUV, double& startDist2) {
    const int i = g.nearestSample(patch, q);
    const auto& pos = g.positions[patch];
    Vec2 best = g.uv[i];
    startDist2 = (pos[i] - q).squaredNorm();
    for (int t : g.vertexTriangles[i]) {
        const Tri& tri = g.triangles[t];
        const Vec3 a = pos[tri[0]], e1 = pos[tri[1]] - a, e2 = pos[tri[2]] - a;
        Eigen::Matrix<double, 3, 2> A;
        A << e1, e2;
        Vec2 w = (A.transpose() * A).ldlt().solve(A.transpose() * (q - a));
        if (!w.allFinite()) continue;
        // Clamp the barycentric coordinates to the triangle.
        w = w.cwiseMax(0.0);
        if (w.sum() > 1) w /= w.sum();
        const double d2 = (a + A * w - q).squaredNorm();
        if (d2 < startDist2) {
            startDist2 = d2;
            best = g.uv[tri[0]] + w.x() * (g.uv[tri[1]] - g.uv[tri[0]]) + w.y() * (g.uv[tri[2]] - g.uv[tri[0]]);
        }
    }
    // Nudge off the boundary so that the first Newton step has room in every direction.
    const double nudge = 2 * tauUV;
    best.x() = std::max(best.x(), nudge);
    best.y() = std::max(best.y(), nudge);
    if (best.x() + best.y() > 1 - nudge) {
        double s = (1 - nudge) / (best.x() + best.y());
        best *= s;
    }
    return best;
}

struct Iterate {
    Vec2 uv;
    SurfacePoint sp;
    double f;
};

Iterate evalAt(const LimitSurface& s, int patch, const Vec2& uv, const Vec3& q) {
    Iterate it{uv, s.evaluate(patch, uv.x(), uv.y()), 0};
    it.f = (it.sp.p - q).squaredNorm();
    return it;
}

double tangentialResidual(const SurfacePoint& sp, const Vec3& r) {
    const double lu = sp.du.norm();
    if (!(lu > 0)) return r.norm();
    const Vec3 e1 = sp.du / lu;
    Vec3 e2 = sp.dv - sp.dv.dot(e1) * e1;
    const double l2 = e2.norm();
    const double a = r.dot(e1);
    if (!(l2 > 1e-12 * sp.dv.norm())) return std::abs(a);  // tangent plane degenerates to a line
    const double b = r.dot(e2 / l2);
    return std::sqrt(a * a + b * b);
}

// 1D refinement along the edge of T nearest to UV (seed: "1D boundary refinement").
Iterate refineOnEdge(const LimitSurface& s, const PatchSampleGrid& g, int patch, const Vec3& q, const Vec2& uv,
                     const ClosestPointOptions& o, int& iterations) {
    static const Vec2 corners[3] = {Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)};
    const double dist[3] = {std::abs(uv.y()), std::abs(1 - uv.x() - uv.y()) / std::sqrt(2.0), std::abs(uv.x())};
    const int e = int(std::min_element(dist, dist + 3) - dist);
    const Vec2 A = corners[e], B = corners[(e + 1) % 3], ab = B - A;
    auto at = [&](double t) { return evalAt(s, patch, A + t * ab, q); };

    // Start from the projection of q onto a polyline of 2 l' + 1 samples along the edge.
    const int n = std::max(2, 2 * g.level);
    double bestT = 0, bestD = std::numeric_limits<double>::infinity();
    Vec3 prev = s.position(patch, A.x(), A.y());
    for (int i = 1; i <= n; ++i) {
        const double t1 = double(i) / n, t0 = double(i - 1) / n;
        const Vec2 x = A + t1 * ab;
        const Vec3 cur = s.position(patch, x.x(), x.y());
        const Vec3 seg = cur - prev;
        double w = seg.squaredNorm() > 0 ? std::clamp((q - prev).dot(seg) / seg.squaredNorm(), 0.0, 1.0) : 0.0;
        const double d = (prev + w * seg - q).squaredNorm();
        if (d < bestD) {
            bestD = d;
            bestT = t0 + w * (t1 - t0);
        }
        prev = cur;
    }
    double t = bestT;
    Iterate it = at(t);
    for (int k = 0; k < o.maxIterations; ++k) {
        ++iterations;
        const Vec3 St = it.sp.du * ab.x() + it.sp.dv * ab.y();
        const Vec3 Stt = it.sp.duu * ab.x() * ab.x() + 2 * it.sp.duv * ab.x() * ab.y() + it.sp.dvv * ab.y() * ab.y();
        const Vec3 r = it.sp.p - q;
        const double g1 = 2 * r.dot(St);
        double g2 = 2 * St.squaredNorm() + 2 * r.dot(Stt);
        if (!(g2 > 0)) g2 = 2 * St.squaredNorm();  // 1D Gauss-Newton
        const double stn = St.norm();
        // Converged: no tangential residual, or pinned at an end with the gradient pointing out.
        if (stn > 0 && std::abs(r.dot(St / stn)) < o.tauMesh) break;
        if ((t <= 0 && g1 > 0) || (t >= 1 && g1 < 0)) break;
        if (!(g2 > 0)) break;
        double tn = t - g1 / g2;
        const bool outside = tn < 0 || tn > 1;
        tn = std::clamp(tn, 0.0, 1.0);
        Iterate next = at(tn);
        if (outside || next.f > it.f) {
            const double lo = std::min(t, tn), hi = std::max(t, tn);
            auto phi = [&](double x) { return (s.position(patch, (A + x * ab).x(), (A + x * ab).y()) - q).squaredNorm(); };
            auto [tb, fb] = boost::math::tools::brent_find_minima(phi, lo, hi, 20);
            if (!(fb < it.f)) break;
            next = at(tb);
            tn = tb;
        }
        const bool stalled = std::abs(std::sqrt(next.f) - std::sqrt(it.f)) < 1e-3 * o.tauMesh;
        t = tn;
        it = next;
        if (stalled) break;
    }
    return it;
}

}  // namespace

PatchPoint closestPointOnPatch(const LimitSurface& s, const PatchSampleGrid& g, int patch, const Vec3& q,
                               const ClosestPointOptions& o) {
    PatchPoint out;
    out.patch = patch;
    double startD2 = 0;
    Iterate it = evalAt(s, patch, startValue(g, patch, q, o.tauUV, startD2), q);
    bool onBoundary = false;
    int stallCount = 0;
    ClosestPointStop stop = ClosestPointStop::IterationCap;
    int k = 0;
    for (; k < o.maxIterations; ++k) {
        const Vec3 r = it.sp.p - q;
        if (o.stopBelow > 0 && it.f < o.stopBelow * o.stopBelow) {
            stop = ClosestPointStop::EarlyExit;
            break;
        }
        if (tangentialResidual(it.sp, r) < o.tauMesh) {
            stop = ClosestPointStop::Converged;
            break;
        }
        const Vec2 grad(2 * it.sp.du.dot(r), 2 * it.sp.dv.dot(r));
        Mat2 H;
        H(0, 0) = 2 * (it.sp.du.dot(it.sp.du) + it.sp.duu.dot(r));
        H(0, 1) = H(1, 0) = 2 * (it.sp.du.dot(it.sp.dv) + it.sp.duv.dot(r));
        H(1, 1) = 2 * (it.sp.dv.dot(it.sp.dv) + it.sp.dvv.dot(r));
        Vec2 delta;
        if (H.determinant() > o.tauUV && H(0, 0) > o.tauUV) {
            delta = -H.inverse() * grad;
        } else {
            Mat2 Hgn;
            Hgn(0, 0) = 2 * it.sp.du.dot(it.sp.du);
            Hgn(0, 1) = Hgn(1, 0) = 2 * it.sp.du.dot(it.sp.dv);
            Hgn(1, 1) = 2 * it.sp.dv.dot(it.sp.dv);
            if (std::abs(Hgn.determinant()) < o.tauUV) {
                const double lambda = o.tauUV * std::max({Hgn(0, 0), Hgn(1, 1), std::abs(Hgn(0, 1))});
                Hgn += lambda * Mat2::Identity();
            }
            if (std::abs(Hgn.determinant()) < o.tauUV) {
                const double gn = grad.norm();
                delta = gn > 0 ? Vec2(-o.tauUV * grad / gn) : Vec2::Zero();
            } else {
                delta = -Hgn.inverse() * grad;
            }
        }
        Vec2 cand = it.uv + delta;
        bool hitBoundary = false;
        if (!insideT(cand)) {
            static const Vec2 corners[3] = {Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)};
            bool snapped = false;
            for (const Vec2& c : corners)
                if ((cand - c).norm() < o.tauUV) {
                    cand = c;
                    snapped = true;
                }
            if (!snapped) cand = clipToT(it.uv, cand);
            hitBoundary = true;
        }
        Iterate next = evalAt(s, patch, cand, q);
        if (next.f > it.f) {
            const Vec2 from = it.uv, dir = cand - it.uv;
            auto phi = [&](double x) {
                const Vec2 y = from + x * dir;
                return (s.position(patch, y.x(), y.y()) - q).squaredNorm();
            };
            auto [sb, fb] = boost::math::tools::brent_find_minima(phi, 0.0, 1.0, 20);
            if (!(fb < it.f)) {
                stop = ClosestPointStop::NoImprovement;
                break;
            }
            next = evalAt(s, patch, from + sb * dir, q);
            hitBoundary = hitBoundary && sb > 1 - 1e-6;
        }
        stallCount = std::abs(std::sqrt(next.f) - std::sqrt(it.f)) < o.tauMesh ? stallCount + 1 : 0;
        it = next;
        if (hitBoundary) {
            onBoundary = true;
            break;
        }
        if (stallCount >= 100) {
            stop = ClosestPointStop::Stalled;
            break;
        }
    }
    int iterations = k;
    if (onBoundary) {
        Iterate edge = refineOnEdge(s, g, patch, q, it.uv, o, iterations);
        if (edge.f <= it.f) it = edge;
        stop = ClosestPointStop::Boundary;
    }
    out.u = it.uv.x();
    out.v = it.uv.y();
    out.p = it.sp.p;
    out.distance = std::sqrt(it.f);
    out.stop = stop;
    out.iterations = iterations;
    return out;
}

}  // namespace medialoop
