#include "medialoop/medial/MedialSpheres.h"
#include "medialoop/medial/SphereGrowthTrace.h"
#include "medialoop/base/Geometry.h"
#include "medialoop/mesh/ExtraordinaryVertices.h"
#include "medialoop/base/Parameters.h"
#include "medialoop/base/Errors.h"
#include "medialoop/surface/PatchBvh.h"
#include "base/CgalKernel.h"
#include "medial/NearFootBound.h"

#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/hilbert_sort.h>
#include <Eigen/Eigenvalues>
#include <tbb/parallel_for.h>

#include <cmath>
#include <limits>

namespace medialoop {

const char* toString(SphereStatus s) {
    switch (s) {
        case SphereStatus::Converged: return "converged";
        case SphereStatus::Unbounded: return "unbounded";
        case SphereStatus::Focal: return "focal";
        case SphereStatus::IterationCap: return "iteration-cap";
        case SphereStatus::Singular: return "singular";
    }
    return "?";
}

const char* toString(GrowthStart s) {
    switch (s) {
        case GrowthStart::PatchHull: return "patch hull bound (Eq. 3.11)";
        case GrowthStart::Fallback: return "fallback bound (D inside, 10 D outside)";
        case GrowthStart::Curvature: return "curvature bound 1/k";
        case GrowthStart::Neighbour: return "neighbour's touch point";
    }
    return "?";
}

namespace {

constexpr int kMaxSphereSteps = 100;  // N_max^sphere (seed ch. 3.1)

// Largest normal curvature of the surface bending towards D (principal curvatures from the
// first and second fundamental forms); a tangent ball on that side cannot be larger than 1/k.
double maxCurvatureTowards(const SurfacePoint& sp, const Vec3& d) {
    Eigen::Matrix2d I, II;
    I << sp.du.dot(sp.du), sp.du.dot(sp.dv), sp.du.dot(sp.dv), sp.dv.dot(sp.dv);
    II << sp.duu.dot(d), sp.duv.dot(d), sp.duv.dot(d), sp.dvv.dot(d);
    if (!(I.determinant() > 0)) return 0;
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> es(II, I);
    if (es.info() != Eigen::Success) return 0;
    return es.eigenvalues().maxCoeff();
}

// Eq. (3.11): a patch whose control points all lie on the D side of the tangent plane at F
// fits in the tangent ball of radius max_j |F - p_j|^2 / (2 <d, p_j - F>), so that ball
// is not empty and bounds the medial radius from above.
double patchRadiusBound(const PatchInfo& info, const Vec3& F, const Vec3& d) {
    double r = 0;
    for (const Vec3& pj : info.patchPoints) {
        const Vec3 w = pj - F;
        const double h = d.dot(w);
        if (!(h > 0)) return std::numeric_limits<double>::infinity();
        r = std::max(r, w.squaredNorm() / (2 * h));
    }
    return r;
}

struct SearchContext {
    const LimitSurface& surface;
    const PatchBvh& bvh;
    const SurfaceSample& foot;
    Vec3 p, d;
    double tau, D;
    double rho;      // curvature limit 1/k (inf if none)
    double r0;       // initial upper bound (Eq. 3.11 or fallback)
    bool fallback;   // r0 is the D / 10D fallback
    ClosestPointOptions cp;
    double nearFocalAccuracy;  // MedialSphereOptions::nearFocalAccuracy
};

SearchContext makeContext(const LimitSurface& s, const PatchBvh& bvh, const SurfaceSample& foot, int side,
                          const MedialSphereOptions& o) {
    SearchContext c{s, bvh, foot, foot.geom.p, Vec3::Zero(), 0, s.diameter(), 0, 0, false, {}, o.nearFocalAccuracy};
    const Vec3 n = foot.geom.normal();
    c.d = side > 0 ? n : Vec3(-n);
    c.tau = tauMesh(c.D, o.tolExp);
    c.cp.tauMesh = c.tau;
    const double k = maxCurvatureTowards(foot.geom, c.d);
    c.rho = k > 0 ? 1.0 / k : std::numeric_limits<double>::infinity();
    // S_F: the patches whose hull holds the foot point (its own patch and the ones sharing it).
    c.r0 = std::numeric_limits<double>::infinity();
    for (const auto& [lb, kk] : bvh.candidates(c.p, 1e-9 * c.D)) c.r0 = std::min(c.r0, patchRadiusBound(s.patch(kk), c.p, c.d));
    c.fallback = !std::isfinite(c.r0);
    if (c.fallback) c.r0 = side > 0 ? 10 * c.D : c.D;
    return c;
}

void setTouch(MedialSphere& m, const SurfaceHit& h) {
    m.touchPatch = h.patch;
    m.touchU = h.u;
    m.touchV = h.v;
    m.touch = h.p;
}

// Sentinel for a sphere that never closes: finite, far away along the normal.
void makeUnbounded(MedialSphere& m, const SearchContext& c) {
    m.status = SphereStatus::Unbounded;
    m.radius = kUnboundedRadiusFactor * c.D;
    m.centre = c.p + m.radius * c.d;
    m.touchPatch = -1;
    m.touch = m.centre;
}

// The first bound's origin, before a neighbour may lower it.
GrowthStart startOf(const SearchContext& c) {
    if (c.rho < c.r0) return GrowthStart::Curvature;
    return c.fallback ? GrowthStart::Fallback : GrowthStart::PatchHull;
}

// Trace steps record only what the search computed anyway, so the search is unchanged by them.
SphereGrowthStep traceStep(const SearchContext& c, double r, const SurfaceHit& hit) {
    SphereGrowthStep s;
    s.radius = r;
    s.centre = c.p + r * c.d;
    s.hit = hit.patch >= 0;
    if (s.hit) s.patch = hit.patch, s.u = hit.u, s.v = hit.v, s.point = hit.p;
    return s;
}

// Shrinking ball: the tangent ball through the nearest surface point q of the current
// centre, r <- |q - p|^2 / (2 <d, q - p>), until no surface point is closer than r - tau.
// Every tangent ball through a surface point contains the medial ball, so r never drops
// below the medial radius; it stops only at a certified empty ball.
MedialSphere shrinkingBall(const SearchContext& c, const MedialSphere* neighbour, SphereGrowthTrace* trace) {
    MedialSphere m;
    const bool curvatureLimited = c.rho < c.r0;
    double r = std::min(c.r0, c.rho);
    bool touched = false, empty = false;
    if (trace) trace->start = startOf(c);
    // A neighbouring foot point's touch point is a surface point like any the search finds: the
    // tangent ball through it contains the medial ball, so it may start the shrinking where
    // the neighbour's sphere ended instead of at r0 (seed 7.2.2). Only one farther than
    // sqrt(tau D) from the foot point: nearer, its rounding would dominate <d, w>.
    if (neighbour && neighbour->status == SphereStatus::Converged && neighbour->touchPatch >= 0) {
        const Vec3 w = neighbour->touch - c.p;
        const double h = 2 * c.d.dot(w);
        if (h > 0 && w.squaredNorm() > c.tau * c.D && w.squaredNorm() / h < r) {
            r = w.squaredNorm() / h;
            m.touchPatch = neighbour->touchPatch;
            m.touchU = neighbour->touchU;
            m.touchV = neighbour->touchV;
            m.touch = neighbour->touch;
            touched = true;
            if (trace) trace->start = GrowthStart::Neighbour;
        }
    }
    if (trace) trace->initialRadius = r;
    int it = 0;
    for (; it < kMaxSphereSteps; ++it) {
        const Vec3 centre = c.p + r * c.d;
        SurfaceHit hit = c.bvh.pointInside(centre, r - c.tau, c.cp);
        m.closestPointCalls += hit.closestPointCalls;
        if (trace) trace->steps.push_back(traceStep(c, r, hit));
        if (hit.patch < 0) {
            empty = true;
            break;
        }
        const Vec3 w = hit.p - c.p;
        const double h = 2 * c.d.dot(w);
        if (!(h > 0)) break;
        setTouch(m, hit);
        touched = true;
        r = std::min(r - c.tau, w.squaredNorm() / h);  // strictly decreasing: no stall on round-off
        if (!(r > 0)) break;
    }
    m.iterations = it;
    m.radius = std::max(r, 0.0);
    m.centre = c.p + m.radius * c.d;
    if (!empty) m.status = SphereStatus::IterationCap;
    else if (touched) m.status = SphereStatus::Converged;
    else if (curvatureLimited) m.status = SphereStatus::Focal;
    else if (c.fallback) makeUnbounded(m, c);
    else m.status = SphereStatus::IterationCap;
    if (m.status == SphereStatus::Focal) m.touch = c.p, m.touchPatch = c.foot.patch, m.touchU = c.foot.u, m.touchV = c.foot.v;
    return m;
}

// Any level-l' sample of a candidate patch strictly inside B(centre, r - tau)?
bool tessellationPreCheck(const SearchContext& c, const Vec3& centre, double r, SurfaceHit& hit) {
    const double lim2 = (r - c.tau) * (r - c.tau);
    const PatchSampleGrid& g = c.bvh.grid();
    for (const auto& [lb, k] : c.bvh.candidates(centre, r)) {
        const auto& pos = g.positions[k];
        for (std::size_t i = 0; i < pos.size(); ++i)
            if ((pos[i] - centre).squaredNorm() < lim2) {
                hit.patch = int(k);
                hit.u = g.domain(int(k)).uv[i].x();
                hit.v = g.domain(int(k)).uv[i].y();
                hit.p = pos[i];
                hit.distance = (pos[i] - centre).norm();
                return true;
            }
    }
    return false;
}

// The seed's radius bisection with the tessellation pre-check (ch. 3.2).
MedialSphere bisection(const SearchContext& c, SphereGrowthTrace* trace) {
    MedialSphere m;
    const bool curvatureLimited = c.rho < c.r0;
    double rmin = 0, rmax = std::min(c.r0, c.rho) + c.tau, rold = -1;
    bool touched = false;
    if (trace) trace->start = startOf(c), trace->initialRadius = rmax;
    int it = 0;
    for (; it < kMaxSphereSteps; ++it) {
        const double r = 0.5 * (rmin + rmax);
        const Vec3 centre = c.p + r * c.d;
        SurfaceHit hit;
        bool intersects = tessellationPreCheck(c, centre, r, hit);
        if (!intersects) {
            ClosestPointOptions cp = c.cp;
            cp.stopBelow = r - c.tau;
            hit = c.bvh.pointInside(centre, r - c.tau, cp);
            m.closestPointCalls += hit.closestPointCalls;
            intersects = hit.patch >= 0;
        }
        if (intersects) {
            rmax = r;
            setTouch(m, hit);
            touched = true;
        } else {
            rmin = r;
        }
        if (trace) {
            SphereGrowthStep s = traceStep(c, r, hit);
            s.lower = rmin;
            s.upper = rmax;
            trace->steps.push_back(s);
        }
        if (std::abs(r - rold) < c.tau) break;
        rold = r;
    }
    m.iterations = it;
    m.radius = rmin;
    m.centre = c.p + rmin * c.d;
    const double top = std::min(c.r0, c.rho);
    if (it >= kMaxSphereSteps) m.status = SphereStatus::IterationCap;
    else if (touched && rmin < top - 2 * c.tau) m.status = SphereStatus::Converged;
    else if (curvatureLimited) m.status = SphereStatus::Focal;
    else if (c.fallback) makeUnbounded(m, c);
    else m.status = touched ? SphereStatus::Converged : SphereStatus::IterationCap;
    if (m.status == SphereStatus::Converged) {
        // The last intersecting probe's point is inside B(rmax); report the sphere's own
        // nearest point apart from the foot point instead.
        SurfaceHit h = c.bvh.nearest(m.centre, rmax - c.tau + 2 * c.tau, c.cp);
        if (h.patch >= 0 && (h.p - c.p).norm() > std::sqrt(c.tau * m.radius)) setTouch(m, h);
    }
    if (m.status == SphereStatus::Focal) m.touch = c.p, m.touchPatch = c.foot.patch, m.touchU = c.foot.u, m.touchV = c.foot.v;
    return m;
}

// Whether the near-foot bound must be computed: the second touch point is within the reach
// (a focal sphere's is the foot point), the foot point is an EV (where the second derivatives
// say nothing of its neighbours' curvature), or some start sample near the foot point, or the curvature at it, gives a
// tangent ball within 20 % of the radius (R varies slowly between start samples, so a
// smaller R between them shows there first). The start samples cost no evaluation.
bool atExtraordinaryVertex(const SearchContext& c) {
    const PatchInfo& info = c.surface.patch(c.foot.patch);
    const double w[3] = {1 - c.foot.u - c.foot.v, c.foot.u, c.foot.v};
    for (int i = 0; i < 3; ++i)
        if (info.cornerExtraordinary[i] && w[i] == 1.0) return true;
    return false;
}

bool nearFocal(const SearchContext& c, const MedialSphere& m, double reach) {
    if (m.touchPatch >= 0 && (m.touch - c.p).norm() < reach) return true;
    if (atExtraordinaryVertex(c)) return true;
    const double near = 1.2 * m.radius;
    if (c.rho < near) return true;
    const PatchSampleGrid& g = c.bvh.grid();
    const double look = 3 * reach, look2 = look * look;
    for (const auto& [lb, k] : c.bvh.candidates(c.p, look)) {
        if (lb > look) continue;
        for (const Vec3& q : g.positions[k]) {
            const Vec3 w = q - c.p;
            const double n2 = w.squaredNorm(), h = c.d.dot(w);
            if (n2 <= look2 && n2 > 0 && h > 0 && n2 < 2 * h * near) return true;
        }
    }
    return false;
}

// The radius to a relative accuracy near focal points (medial/NearFootBound.h): a tangent
// ball through any surface point contains the medial ball, so the smaller R(q) is a valid
// radius; at an interior minimum of R the ball touches the surface at q, a second touch point
// next to the foot point (status converged, with that touch point).
void tightenNearFoot(const SearchContext& c, MedialSphere& m, SphereGrowthTrace* trace) {
    if (!(c.nearFocalAccuracy > 0)) return;
    if (m.status != SphereStatus::Converged && m.status != SphereStatus::Focal) return;
    // At a singular EV the radius tends to 0 and is certified to tau only (Singular).
    if (singularProximity(c.surface, c.foot.patch, c.foot.u, c.foot.v).atSingular) return;
    const double reach = nearFootReach(m.radius, c.tau, c.nearFocalAccuracy);
    if (!nearFocal(c, m, reach)) return;
    const NearFootBound b = nearFootRadiusBound(c.surface, c.bvh, c.foot, c.d, reach, atExtraordinaryVertex(c));
    if (!(b.radius < m.radius)) return;
    m.radius = b.radius;
    m.centre = c.p + m.radius * c.d;
    setTouch(m, b.at);
    if (trace) trace->nearFootBound = true, trace->nearFootRadius = m.radius, trace->nearFootPoint = b.at.p;
    // B(c, R(q)) is empty (to eta) and touches the surface again at q, away from the foot point.
    m.status = SphereStatus::Converged;
}

}  // namespace

SingularProximity singularProximity(const LimitSurface& surface, int patch, double u, double v) {
    const PatchInfo& info = surface.patch(patch);
    const double w[3] = {1 - u - v, u, v};  // barycentric weight of each corner
    SingularProximity p;
    for (int i = 0; i < 3; ++i) {
        if (!info.cornerExtraordinary[i] || loopEigenstructure(info.cornerValence[i]).boundedCurvature) continue;
        if (w[i] >= 0.5) p.nearSingular = true;
        if (w[i] == 1.0) p.atSingular = true;
    }
    return p;
}

MedialSphere growMedialSphere(const LimitSurface& surface, const PatchBvh& bvh, const SurfaceSample& foot, int side,
                              const MedialSphereOptions& options, const MedialSphere* neighbour,
                              SphereGrowthTrace* trace) {
    const SearchContext c = makeContext(surface, bvh, foot, side, options);
    if (trace) {
        *trace = SphereGrowthTrace{};
        trace->search = options.search;
        trace->side = side;
        trace->foot = c.p;
        trace->direction = c.d;
        trace->tau = c.tau;
        trace->diameter = c.D;
    }
    MedialSphere m =
        options.search == RadiusSearch::Bisection ? bisection(c, trace) : shrinkingBall(c, neighbour, trace);
    tightenNearFoot(c, m, trace);
    // A focal sphere next to a singular EV is limited by the EV's unbounded curvature, not by a
    // regular point's: say so. At the EV itself every bounded sphere is (seed ch. 7.2.1).
    if (m.status != SphereStatus::Unbounded) {
        const SingularProximity near = singularProximity(surface, foot.patch, foot.u, foot.v);
        if (near.atSingular || (near.nearSingular && m.status == SphereStatus::Focal)) m.status = SphereStatus::Singular;
    }
    if (trace) trace->result = m;
    return m;
}

namespace {
// The foot points in CGAL's Hilbert order (deterministic, unlike spatial_sort's random
// rounds): consecutive ones are close, whatever the tessellation's numbering.
std::vector<int> spatialOrder(const Tessellation& foot) {
    std::vector<cgal::Point> points;
    points.reserve(foot.vertices.size());
    for (const SurfaceSample& v : foot.vertices) points.push_back(cgal::toPoint(v.geom.p));
    // Keys of the property map's own key type, which CGAL's dimension dispatch matches.
    using Map = CGAL::Pointer_property_map<cgal::Point>::type;
    using Traits = CGAL::Spatial_sort_traits_adapter_3<cgal::Kernel, Map>;
    std::vector<Traits::Point_3> keys(points.size());
    for (std::size_t i = 0; i < keys.size(); ++i) keys[i] = i;
    CGAL::hilbert_sort(keys.begin(), keys.end(), Traits(CGAL::make_property_map(points)));
    return std::vector<int>(keys.begin(), keys.end());
}
}  // namespace

MedialSpheres computeMedialSpheres(const LimitSurface& surface, const PatchBvh& bvh, const Tessellation& foot,
                                   const MedialSphereOptions& options, const ProgressCallback& progress,
                                   const CancelToken* cancel) {
    checkRange(kTolExp, options.tolExp);
    MedialSpheres out;
    out.tauMesh = tauMesh(surface.diameter(), options.tolExp);
    const int n = int(foot.vertices.size());
    out.inner.resize(n);
    out.outer.resize(n);
    StageProgress stage("medial spheres", n, progress, cancel);
    // Gather/scatter: every foot point writes only its own two slots. The foot points go in
    // Hilbert order, and within a chunk each starts from its predecessor's sphere, a neighbour;
    // the simple partitioner cuts the same chunks for any number of threads, so the result
    // does not depend on it (nor on the scheduler).
    const std::vector<int> order = spatialOrder(foot);
    tbb::parallel_for(
        tbb::blocked_range<int>(0, n, kSphereChunk),
        [&](const tbb::blocked_range<int>& range) {
            for (int j = range.begin(); j != range.end(); ++j) {
                stage.checkCancelled();  // per foot point: a chunk can take seconds
                const int i = order[j], prev = j > range.begin() ? order[j - 1] : -1;
                out.inner[i] = growMedialSphere(surface, bvh, foot.vertices[i], -1, options, prev >= 0 ? &out.inner[prev] : nullptr);
                out.outer[i] = growMedialSphere(surface, bvh, foot.vertices[i], +1, options, prev >= 0 ? &out.outer[prev] : nullptr);
            }
            stage.step(range.size());
        },
        tbb::simple_partitioner());
    stage.finish();
    return out;
}

}  // namespace medialoop
