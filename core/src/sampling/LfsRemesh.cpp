// CGAL Mesh_3 (restricted Delaunay refinement) lives in this one file: it compiles slowly.
#include "medialoop/sampling/LfsRemesh.h"
#include "medialoop/base/Errors.h"
#include "medialoop/base/Geometry.h"
#include "medialoop/base/Parameters.h"
#include "medialoop/mesh/ExtraordinaryVertices.h"
#include "medialoop/surface/Tessellation.h"
#include "base/CgalKernel.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Fuzzy_sphere.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/repair.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polyhedral_mesh_domain_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/facets_in_complex_3_to_triangle_mesh.h>
#include <CGAL/make_mesh_3.h>

#include <boost/iterator/counting_iterator.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <memory>

namespace medialoop {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point3 = K::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point3>;
using Domain = CGAL::Polyhedral_mesh_domain_3<SurfaceMesh, K>;
using Tr = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Tr>;
using Criteria = CGAL::Mesh_criteria_3<Tr>;
namespace PMP = CGAL::Polygon_mesh_processing;

Vec3 toVec(const Point3& p) { return Vec3(p.x(), p.y(), p.z()); }

// Where the certificate failed in the earlier rounds: each round's failures make a layer of
// balls, and sizes inside any ball of a layer are multiplied by that layer's factor once (so
// a point that fails again is refined again, but a cluster of failures does not compound).
class SizeRefinements {
public:
    void addLayer(const std::vector<Vec3>& centres, const std::vector<double>& radii, double factor) {
        auto layer = std::make_unique<Layer>();
        for (const Vec3& c : centres) layer->centres.push_back(cgal::toPoint(c));
        layer->radius = radii;
        layer->factor = factor;
        for (double r : radii) layer->rmax = std::max(layer->rmax, r);
        layer->tree = std::make_unique<cgal::IndexedTree>(
            boost::counting_iterator<std::size_t>(0), boost::counting_iterator<std::size_t>(layer->centres.size()),
            cgal::IndexedTree::Splitter(), cgal::IndexedTraits(cgal::IndexedPointMap{&layer->centres}));
        layer->tree->build();  // now, so that Mesh_3's queries only read
        layers_.push_back(std::move(layer));
    }
    double at(const Point3& p) const {
        double f = 1;
        std::vector<std::size_t> hits;
        for (const auto& l : layers_) {
            hits.clear();
            const cgal::IndexedTraits traits(cgal::IndexedPointMap{&l->centres});
            l->tree->search(std::back_inserter(hits), CGAL::Fuzzy_sphere<cgal::IndexedTraits>(p, l->rmax, 0, traits));
            for (std::size_t i : hits)
                if (CGAL::squared_distance(p, l->centres[i]) < l->radius[i] * l->radius[i]) {
                    f *= l->factor;
                    break;
                }
        }
        return f;
    }

private:
    struct Layer {
        std::vector<cgal::Point> centres;
        std::vector<double> radius;
        double factor = 1, rmax = 0;
        std::unique_ptr<cgal::IndexedTree> tree;
    };
    std::vector<std::unique_ptr<Layer>> layers_;
};

// size(p) = scale lfs(p) (times the refinements' factors), at most maxSize; at least minSize
// only within delta / 2 of a singular EV (lfs -> 0 there and nothing is guaranteed within
// delta; a facet of size minSize <= delta / 4 centred there stays inside the disk, so the
// facets at the disk's rim follow lfs), elsewhere at
// least floorSize (a guard against endless refinement). Mesh_3 asks it at the surface
// Delaunay balls' centres.
// CGAL's Delaunay refinement takes no cancel token and no budget, but asks the size field at
// every facet it considers: the field counts the queries (sequential, so the count is
// deterministic) and throws from inside the refinement on cancellation or past the budget.
struct RefinementGuard {
    const CancelToken* cancel = nullptr;
    long queries = 0;
    long maxQueries = 0;  // 0: no budget
    void tick() {
        ++queries;
        if (cancel && (queries & 255) == 0 && cancel->cancelled()) throw Cancelled();
        if (maxQueries > 0 && queries > maxQueries) throw RemeshTooLarge(maxQueries);
    }
};

// Mesh_3 works in a frame of unit size: the control mesh's bounding-box centre at the origin,
// lengths in units of D. Its initial-point search and error bounds are not scale-invariant
// (a mesh scaled by 1e25 or 1e-12 never left "round 1 0%"); the surface is.
struct UnitFrame {
    Vec3 centre;
    double D;
    Point3 toUnit(const Vec3& x) const {
        const Vec3 u = (x - centre) / D;
        return Point3(u.x(), u.y(), u.z());
    }
    Vec3 toWorld(const Point3& p) const { return centre + D * toVec(p); }
};

struct LfsSizeField {
    using FT = K::FT;
    using Point_3 = Point3;
    using Index = Domain::Index;
    const LfsOracle* lfs;
    const std::vector<Vec3>* singular;
    const SizeRefinements* refinements;
    double scale, minSize, maxSize, floorSize, delta, fraction;
    RefinementGuard* guard;
    const UnitFrame* frame;
    // In world units, at a world point.
    double size(const Vec3& x) const {
        double lower = floorSize;
        for (const Vec3& e : *singular)
            if ((x - e).norm() < 0.5 * delta) lower = minSize;
        return std::clamp(scale * refinements->at(cgal::toPoint(x)) * lfs->lfs(x), lower, maxSize);
    }
    // Mesh_3's query, in the unit frame.
    FT operator()(const Point_3& p, const int, const Index&) const {
        guard->tick();
        return fraction * size(frame->toWorld(p)) / frame->D;
    }
};

double smallestAngleDeg(const Vec3& a, const Vec3& b, const Vec3& c) {
    auto angle = [](const Vec3& p, const Vec3& q, const Vec3& r) {
        const Vec3 u = q - p, v = r - p;
        return std::atan2(u.cross(v).norm(), u.dot(v)) * 180.0 / M_PI;
    };
    return std::min({angle(a, b, c), angle(b, c, a), angle(c, a, b)});
}

// The refined complex's facets as a closed outward mesh with every vertex moved onto the limit
// surface (the nearest point, found from the domain point), and its shape and topology checks.
void finishRemesh(const PatchBvh& bvh, SurfaceMesh& sm, double D, int tolExp, Remesh& out) {
    RemeshQuality& q = out.quality;
    q = {};
    q.closed = CGAL::is_closed(sm);
    // One pass over the mesh: is_non_manifold_vertex per vertex scans every halfedge (hours at
    // 600k facets).
    std::vector<SurfaceMesh::Halfedge_index> pinched;
    PMP::non_manifold_vertices(sm, std::back_inserter(pinched));
    q.manifold = pinched.empty();
    if (q.closed && !PMP::is_outward_oriented(sm)) PMP::reverse_face_orientations(sm);
    q.outward = q.closed && PMP::is_outward_oriented(sm);

    std::vector<SurfaceMesh::Vertex_index> verts(sm.vertices().begin(), sm.vertices().end());
    std::vector<EpsSample> samples(verts.size());
    ClosestPointOptions cp;
    cp.tauMesh = tauMesh(D, tolExp);
    cp.multiStart = 4;
    tbb::parallel_for(std::size_t(0), verts.size(), [&](std::size_t i) {
        const Vec3 p = toVec(sm.point(verts[i]));
        SurfaceHit h = bvh.nearest(p, 0.05 * D, cp);
        // A coarse domain (--domain-level 1: the control polygon's limit points) can put a
        // vertex farther off; every point within the box is within 2 D of the surface.
        if (h.patch < 0) h = bvh.nearest(p, 2 * D, cp);
        EpsSample& e = samples[i];
        if (h.patch < 0) throw std::runtime_error("remesh: a vertex far from the limit surface");
        e = {h.patch, h.u, h.v, h.p, 0, 0.0};
    });
    for (std::size_t i = 0; i < verts.size(); ++i) {
        q.maxProjection = std::max(q.maxProjection, (samples[i].p - toVec(sm.point(verts[i]))).norm());
        sm.point(verts[i]) = Point3(samples[i].p.x(), samples[i].p.y(), samples[i].p.z());
    }
    q.selfIntersecting = PMP::does_self_intersect(sm);

    out.vertices.samples = std::move(samples);
    out.vertices.triangles.clear();
    std::vector<double> angles;
    const auto& smp = out.vertices.samples;
    for (auto f : sm.faces()) {
        Tri t{};
        int j = 0;
        for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) t[j++] = int(v.idx());
        out.vertices.triangles.push_back(t);
        angles.push_back(smallestAngleDeg(smp[t[0]].p, smp[t[1]].p, smp[t[2]].p));
    }
    std::sort(angles.begin(), angles.end());
    q.minAngleDeg = angles.front();
    q.angleQ01 = angles[std::size_t(0.01 * double(angles.size() - 1))];
    q.fractionAtLeast25 = double(angles.end() - std::lower_bound(angles.begin(), angles.end(), 25.0)) / double(angles.size());
}

}  // namespace

int remeshDomainLevel(const RemeshOptions& o, int controlFaces) {
    if (o.domainLevel > 0) return o.domainLevel;
    return std::clamp(int(std::sqrt(120000.0 / std::max(controlFaces, 1))), 2, 16);
}

double defaultRemeshSizeScale(const RemeshOptions& o) {
    if (o.sizeScale > 0) return o.sizeScale;
    return o.certify ? 0.8 * o.eps : 0.9 * o.eps / (1 + o.eps);
}

RemeshTooLarge::RemeshTooLarge(long sizeQueries)
    : InputError("remesh: the Delaunay refinement stopped at its limit of " + std::to_string(sizeQueries) +
                 " size queries (about " + std::to_string(sizeQueries / kSizeQueriesPerTriangle) +
                 " triangles): the sizes asked for (size scale x lfs) need more; raise eps or --size-scale, or --force") {}

Remesh remeshLimitSurface(const PatchBvh& bvh, const LfsOracle& lfs, const RemeshOptions& o,
                          const ProgressCallback& progress, const CancelToken* cancel) {
    checkEps(o.eps);
    if (!(o.facetAngle > 0 && o.facetAngle <= 30))
        throw InputError("facet angle " + std::to_string(o.facetAngle) + " outside (0, 30] degrees");
    if (!(o.sizeScale >= 0) || !std::isfinite(o.sizeScale)) throw InputError("size scale must be >= 0");
    if (o.maxRounds < 1) throw InputError("remesh rounds must be >= 1");
    if (!(o.refineFactor > 0 && o.refineFactor < 1)) throw InputError("remesh refinement factor outside (0, 1)");
    const LimitSurface& s = bvh.surface();
    const int domainLevel = remeshDomainLevel(o, int(s.controlMesh().faces.size()));
    checkRange(kTessellationLevel, domainLevel);
    const double D = s.diameter();
    EpsSamplingOptions so;
    so.tolExp = o.tolExp;
    so.singularRadius = o.singularRadius;
    const double delta = singularRadius(so, D);

    Remesh out;
    out.eps = o.eps;
    out.sizeScale = defaultRemeshSizeScale(o);
    out.singularRadius = delta;
    out.vertices.eps = o.eps;
    out.vertices.singularRadius = delta;

    // The polyhedral domain: a fine uniform tessellation (closed, outward), the same every round.
    const Tessellation fine = tessellate(s, domainLevel, {}, cancel);
    out.domainLevel = domainLevel;
    UnitFrame frame{Vec3::Zero(), D};
    {
        const TriMesh& control = s.controlMesh();
        Vec3 lo = control.points.front(), hi = lo;
        for (const Vec3& p : control.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
        frame.centre = 0.5 * (lo + hi);
    }
    SurfaceMesh domainMesh;
    {
        std::vector<SurfaceMesh::Vertex_index> vi;
        for (const auto& v : fine.vertices) vi.push_back(domainMesh.add_vertex(frame.toUnit(v.geom.p)));
        for (const Tri& t : fine.triangles) domainMesh.add_face(vi[t[0]], vi[t[1]], vi[t[2]]);
    }
    Domain domain(domainMesh);
    const double minSize = o.minSize > 0 ? std::min(o.minSize, delta / 4) : delta / 4, maxSize = o.maxSize > 0 ? o.maxSize : D / 4;
    std::vector<Vec3> singular;  // limit points of the singular EVs (vertex i of FINE is control vertex i)
    for (const ExtraordinaryVertex& ev : extraordinaryVertices(s.controlMesh()))
        if (ev.singular()) singular.push_back(fine.vertices[ev.vertex].geom.p);
    const double floorSize = 10 * tauMesh(D, o.tolExp);
    SizeRefinements refinements;

    for (int round = 1;; ++round) {
        StageProgress stage("remesh: Delaunay refinement (round " + std::to_string(round) + ")", 2, progress, cancel);
        RefinementGuard guard{cancel, 0, o.maxTriangles > 0 ? kSizeQueriesPerTriangle * o.maxTriangles : 0};
        const LfsSizeField size{&lfs,    &singular, &refinements, out.sizeScale, minSize,
                                maxSize, floorSize, delta,        1.0,           &guard, &frame};
        const LfsSizeField distance{&lfs,    &singular, &refinements, out.sizeScale,       minSize,
                                    maxSize, floorSize, delta,        o.distanceFraction, &guard, &frame};
        namespace params = CGAL::parameters;
        const Criteria criteria(params::facet_angle = o.facetAngle, params::facet_size = size,
                                params::facet_distance = distance,
                                params::facet_topology = CGAL::FACET_VERTICES_ON_SAME_SURFACE_PATCH);
        const C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, params::no_perturb(), params::no_exude(),
                                                  params::manifold());
        SurfaceMesh sm;
        CGAL::facets_in_complex_3_to_triangle_mesh(c3t3, sm);
        for (auto v : sm.vertices()) {
            const Vec3 x = frame.toWorld(sm.point(v));
            sm.point(v) = Point3(x.x(), x.y(), x.z());
        }
        stage.step();
        if (sm.number_of_faces() == 0) throw InputError("remesh: Delaunay refinement produced no facets");
        finishRemesh(bvh, sm, D, o.tolExp, out);
        stage.step();
        stage.finish();
        RemeshRound r{long(out.vertices.triangles.size()), 0, 0};
        if (!o.certify) {
            out.rounds.push_back(r);
            return out;
        }
        EpsCertificateOptions co;
        co.eps = o.eps;
        co.singularRadius = delta;
        co.tolExp = o.tolExp;
        std::vector<Vec3> points;
        for (const EpsSample& e : out.vertices.samples) points.push_back(e.p);
        out.certificate = certifyEpsSample(s, lfs, points, co, progress, cancel);
        r.violations = out.certificate.violations;
        r.undecided = out.certificate.undecided;
        out.rounds.push_back(r);
        if (out.certificate.certified() || round >= o.maxRounds) return out;
        // Refine around every failure: a ball a few local sizes wide, one per cluster of
        // failures (the first failure of the fixed order stands for the ones near it).
        std::vector<Vec3> centres;
        std::vector<double> radii;
        for (const EpsCertificateFailure& f : out.certificate.failures) {
            bool covered = false;
            for (std::size_t i = 0; i < centres.size() && !covered; ++i)
                covered = (centres[i] - f.p).norm() < 0.5 * radii[i];
            if (!covered) centres.push_back(f.p), radii.push_back(2 * size.size(f.p));
        }
        refinements.addLayer(centres, radii, o.refineFactor);
    }
}

RemeshBudgetFit fitRemeshBudget(const PatchBvh& bvh, const LfsOracle& lfs, long triangles, RemeshOptions o,
                                const ProgressCallback& progress, const CancelToken* cancel) {
    if (triangles < 1) throw InputError("triangle budget must be positive");
    RemeshBudgetFit fit;
    // A budget sets the size, not eps: no certificate rounds (the analysis reports the eps reached).
    o.certify = false;
    double scale = defaultRemeshSizeScale(o);
    double bestError = std::numeric_limits<double>::infinity();
    // Triangles ~ scale^-2 while lfs governs the sizes; the exponent is re-fitted from the
    // last two probes (it flattens once the size clamp or the facet angle takes over).
    double exponent = -2;
    for (int step = 0; step < 10; ++step) {
        o.sizeScale = scale;
        Remesh r = remeshLimitSurface(bvh, lfs, o, progress, cancel);
        const long n = long(r.vertices.triangles.size());
        fit.probes.push_back({scale, n});
        const double error = std::abs(double(n - triangles)) / double(triangles);
        if (error < bestError) bestError = error, fit.remesh = std::move(r);
        if (error <= 0.03) break;
        if (fit.probes.size() >= 2) {
            const auto& [s0, n0] = fit.probes[fit.probes.size() - 2];
            const double e = std::log(double(n) / double(n0)) / std::log(scale / s0);
            if (std::isfinite(e) && e < -0.5 && e > -4) exponent = e;
        }
        scale *= std::pow(double(triangles) / double(n), 1.0 / exponent);
    }
    return fit;
}

}  // namespace medialoop
