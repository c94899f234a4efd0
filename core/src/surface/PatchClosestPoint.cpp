#include "medialoop/surface/PatchClosestPoint.h"
#include "medialoop/base/Geometry.h"

#include <boost/math/tools/minima.hpp>
#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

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

// Largest s >= 0 with a + s d inside T (a inside T).
double maxStepInT(const Vec2& a, const Vec2& d) {
    double s = std::numeric_limits<double>::infinity();
    if (d.x() < 0) s = std::min(s, -a.x() / d.x());
    if (d.y() < 0) s = std::min(s, -a.y() / d.y());
    if (d.x() + d.y() > 0) s = std::min(s, (1 - a.x() - a.y()) / (d.x() + d.y()));
    return std::isfinite(s) ? std::max(0.0, s) : 0.0;
}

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

// Squared distances from Q to the grid samples of PATCH, in a per-thread buffer (the start
// value and the multi-start both read them) and the index of the nearest.
const std::vector<double>& sampleDistances(const PatchSampleGrid& g, int patch, const Vec3& q, int& nearest) {
    thread_local std::vector<double> d;
    const auto& pos = g.positions[patch];
    d.resize(pos.size());
    nearest = 0;
    for (std::size_t i = 0; i < pos.size(); ++i) {
        d[i] = (pos[i] - q).squaredNorm();
        if (d[i] < d[nearest]) nearest = int(i);
    }
    return d;
}

// Start value: q projected onto the grid triangles around grid sample I, the nearest.
Vec2 startValue(const PatchSampleGrid& g, int patch, const Vec3& q, int i, double tauUV, double& startDist2) {
    const SampleDomain& dom = g.domain(patch);
    const auto& pos = g.positions[patch];
    Vec2 best = dom.uv[i];
    startDist2 = (pos[i] - q).squaredNorm();
    for (int t : dom.vertexTriangles[i]) {
        const Tri& tri = dom.triangles[t];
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
            best = dom.uv[tri[0]] + w.x() * (dom.uv[tri[1]] - dom.uv[tri[0]]) + w.y() * (dom.uv[tri[2]] - dom.uv[tri[0]]);
        }
    }
    // Nudge off the boundary so that the first Newton step has room in every direction.
    return nudgeIntoTriangle(best, 2 * tauUV);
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

// Distance in (u, v) from UV to edge E of T (edge j runs from corner j to corner j+1).
double edgeDistance(const Vec2& uv, int e) {
    return e == 0 ? std::abs(uv.y()) : (e == 1 ? std::abs(1 - uv.x() - uv.y()) / std::sqrt(2.0) : std::abs(uv.x()));
}

// 1D refinement along edge E of T (seed: "1D boundary refinement").
Iterate refineOnEdge(const LimitSurface& s, const PatchSampleGrid& g, int patch, const Vec3& q, int e,
                     const ClosestPointOptions& o, int& iterations) {
    static const Vec2 corners[3] = {Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)};
    const Vec2 A = corners[e], B = corners[(e + 1) % 3], ab = B - A;
    auto at = [&](double t) { return evalAt(s, patch, A + t * ab, q); };

    // Start from the projection of q onto a polyline of 2 l' + 1 samples along the edge (l' the
    // cap of the grid levels: evaluated here, not stored).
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

struct NewtonResult {
    Iterate it;
    bool onBoundary = false;
    ClosestPointStop stop = ClosestPointStop::IterationCap;
    int iterations = 0;
};

// The 2D Newton phase from START until convergence, a stop criterion, or leaving T.
NewtonResult newton2D(const LimitSurface& s, int patch, const Vec3& q, Iterate it, const ClosestPointOptions& o) {
    NewtonResult res;
    int stallCount = 0;
    int k = 0;
    for (; k < o.maxIterations; ++k) {
        const Vec3 r = it.sp.p - q;
        if (o.stopBelow > 0 && it.f < o.stopBelow * o.stopBelow) {
            res.stop = ClosestPointStop::EarlyExit;
            break;
        }
        if (tangentialResidual(it.sp, r) < o.tauMesh) {
            res.stop = ClosestPointStop::Converged;
            break;
        }
        const Vec2 grad(2 * it.sp.du.dot(r), 2 * it.sp.dv.dot(r));
        Mat2 H;
        H(0, 0) = 2 * (it.sp.du.dot(it.sp.du) + it.sp.duu.dot(r));
        H(0, 1) = H(1, 0) = 2 * (it.sp.du.dot(it.sp.dv) + it.sp.duv.dot(r));
        H(1, 1) = 2 * (it.sp.dv.dot(it.sp.dv) + it.sp.dvv.dot(r));
        // Singularity tests relative to the Gauss-Newton matrix 2 J^T J, so that they do not
        // depend on the model's scale (the seed's tau_UV thresholds, made dimensionless).
        Mat2 Hgn;
        Hgn(0, 0) = 2 * it.sp.du.dot(it.sp.du);
        Hgn(0, 1) = Hgn(1, 0) = 2 * it.sp.du.dot(it.sp.dv);
        Hgn(1, 1) = 2 * it.sp.dv.dot(it.sp.dv);
        const double gnScale = Hgn(0, 0) * Hgn(1, 1);
        Vec2 delta;
        if (H.determinant() > o.tauUV * gnScale && H(0, 0) > o.tauUV * Hgn(0, 0)) {
            delta = -H.inverse() * grad;
        } else {
            if (std::abs(Hgn.determinant()) < o.tauUV * gnScale) {
                const double lambda = o.tauUV * std::max({Hgn(0, 0), Hgn(1, 1), std::abs(Hgn(0, 1))});
                Hgn += lambda * Mat2::Identity();
            }
            if (!(std::abs(Hgn.determinant()) >= o.tauUV * gnScale) || !(gnScale > 0)) {
                const double gn = grad.norm();
                delta = gn > 0 ? Vec2(-o.tauUV * grad / gn) : Vec2::Zero();
            } else {
                delta = -Hgn.inverse() * grad;
            }
        }
        // At a saddle (H indefinite) the gradient can vanish while a lower valley lies along
        // the direction of negative curvature: try it too, and keep whichever step is better.
        if (!(H.determinant() > 0 && H(0, 0) > 0)) {
            Eigen::SelfAdjointEigenSolver<Mat2> es(H);
            if (es.eigenvalues()(0) < 0) {
                Vec2 e = es.eigenvectors().col(0);
                if (e.dot(grad) > 0) e = -e;
                const double smax = maxStepInT(it.uv, e);
                if (smax > 1e-12) {
                    auto phi = [&](double x) {
                        const Vec2 y = it.uv + x * e;
                        return (s.position(patch, y.x(), y.y()) - q).squaredNorm();
                    };
                    auto [sb, fb] = boost::math::tools::brent_find_minima(phi, 0.0, smax, 30);
                    const Vec2 gnTry = it.uv + delta;
                    const double fGn = insideTriangle(gnTry) ? (s.position(patch, gnTry.x(), gnTry.y()) - q).squaredNorm()
                                                      : std::numeric_limits<double>::infinity();
                    if (fb < it.f && fb < fGn) delta = sb * e;
                }
            }
        }
        Vec2 cand = it.uv + delta;
        bool hitBoundary = false;
        if (!insideTriangle(cand)) {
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
                res.stop = ClosestPointStop::NoImprovement;
                // A step that cannot improve from the boundary still wants the edge search.
                res.onBoundary = !insideTriangle(it.uv + 1e-9 * dir) || it.uv.x() <= 0 || it.uv.y() <= 0 ||
                                 it.uv.x() + it.uv.y() >= 1;
                break;
            }
            next = evalAt(s, patch, from + sb * dir, q);
            hitBoundary = hitBoundary && sb > 1 - 1e-6;
        }
        stallCount = std::abs(std::sqrt(next.f) - std::sqrt(it.f)) < o.tauMesh ? stallCount + 1 : 0;
        it = next;
        if (hitBoundary) {
            res.onBoundary = true;
            break;
        }
        if (stallCount >= 100) {
            res.stop = ClosestPointStop::Stalled;
            break;
        }
    }
    res.it = it;
    res.iterations = k;
    return res;
}

}  // namespace

namespace {

// 1D refinement on each edge of T that IT lies on (both edges at a corner), keeping the
// best; true if an edge optimum replaced IT.
bool refineOnTouchedEdges(const LimitSurface& s, const PatchSampleGrid& g, int patch, const Vec3& q,
                          const ClosestPointOptions& o, Iterate& it, int& iterations) {
    const Vec2 at = it.uv;
    bool replaced = false;
    for (int e = 0; e < 3; ++e) {
        if (edgeDistance(at, e) > 1e-9) continue;
        Iterate edge = refineOnEdge(s, g, patch, q, e, o, iterations);
        if (edge.f <= it.f) it = edge, replaced = true;
    }
    return replaced;
}

// Newton (2D, then 1D on the boundary) from one start value.
PatchPoint solveFrom(const LimitSurface& s, const PatchSampleGrid& g, int patch, const Vec3& q, const Vec2& start,
                     const ClosestPointOptions& o) {
    PatchPoint out;
    out.patch = patch;
    NewtonResult nr = newton2D(s, patch, q, evalAt(s, patch, start, q), o);
    Iterate it = nr.it;
    ClosestPointStop stop = nr.stop;
    int iterations = nr.iterations;
    if (nr.onBoundary) {
        // 1D Newton on the edge the iterate stopped on (both edges at a corner).
        stop = ClosestPointStop::Boundary;
        refineOnTouchedEdges(s, g, patch, q, o, it, iterations);
        // If the descent direction at the edge optimum points into T, the minimum is interior
        // after all: one more 2D run from there, nudged inside.
        const Vec3 r = it.sp.p - q;
        const Vec2 grad(2 * it.sp.du.dot(r), 2 * it.sp.dv.dot(r));
        const Vec2 probe = it.uv - 1e-6 * grad.normalized();
        if (grad.norm() > 0 && insideTriangle(probe) && !(it.f <= o.tauMesh * o.tauMesh)) {
            const Vec2 inner = nudgeIntoTriangle(it.uv, 2 * o.tauUV);
            NewtonResult again = newton2D(s, patch, q, evalAt(s, patch, inner, q), o);
            iterations += again.iterations;
            if (again.it.f < it.f) {
                it = again.it;
                stop = again.stop;
                if (again.onBoundary && refineOnTouchedEdges(s, g, patch, q, o, it, iterations))
                    stop = ClosestPointStop::Boundary;
            }
        }
    }
    out.u = it.uv.x();
    out.v = it.uv.y();
    out.p = it.sp.p;
    out.distance = std::sqrt(it.f);
    out.stop = stop;
    out.iterations = iterations;
    return out;
}

// Grid samples that are local minima of the distance to Q among their grid neighbours,
// nearest first: one Newton start per valley the grid resolves.
std::vector<int> localMinimaSamples(const PatchSampleGrid& g, int patch, const std::vector<double>& d, int maxCount) {
    const SampleDomain& dom = g.domain(patch);
    std::vector<std::pair<double, int>> minima;
    for (std::size_t i = 0; i < d.size(); ++i) {
        bool isMin = true;
        for (int j : dom.vertexNeighbours[i])
            if (d[j] < d[i]) {
                isMin = false;
                break;
            }
        if (isMin) minima.emplace_back(d[i], int(i));
    }
    std::sort(minima.begin(), minima.end());
    std::vector<int> out;
    for (std::size_t i = 0; i < minima.size() && int(i) < maxCount; ++i) out.push_back(minima[i].second);
    return out;
}

}  // namespace

PatchPoint closestPointOnPatch(const LimitSurface& s, const PatchSampleGrid& g, int patch, const Vec3& q,
                               const ClosestPointOptions& o) {
    double startD2 = 0;
    int nearest = 0;
    const std::vector<double>& d = sampleDistances(g, patch, q, nearest);
    PatchPoint best = solveFrom(s, g, patch, q, startValue(g, patch, q, nearest, o.tauUV, startD2), o);
    if (o.multiStart > 1 && best.stop != ClosestPointStop::EarlyExit) {
        for (int i : localMinimaSamples(g, patch, d, o.multiStart)) {
            if (i == nearest) continue;
            PatchPoint other = solveFrom(s, g, patch, q, nudgeIntoTriangle(g.domain(patch).uv[i], 2 * o.tauUV), o);
            best.iterations += other.iterations;
            if (other.distance < best.distance) {
                other.iterations = best.iterations;
                best = other;
            }
            if (o.stopBelow > 0 && best.distance < o.stopBelow) break;
        }
    }
    return best;
}

}  // namespace medialoop
