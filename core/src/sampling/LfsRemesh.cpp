// CGAL Mesh_3 (restricted Delaunay refinement) lives in this one file: it compiles slowly.
#include "medialoop/sampling/LfsRemesh.h"
#include "medialoop/base/Errors.h"
#include "medialoop/base/Geometry.h"
#include "medialoop/base/Parameters.h"
#include "medialoop/mesh/ExtraordinaryVertices.h"
#include "medialoop/surface/Tessellation.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/repair.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polyhedral_mesh_domain_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/facets_in_complex_3_to_triangle_mesh.h>
#include <CGAL/make_mesh_3.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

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

// size(p) = scale lfs(p), at most maxSize; at least minSize only within delta of a singular
// EV (where lfs -> 0 and nothing is guaranteed), elsewhere at least floorSize (a guard against
// endless refinement). Mesh_3 asks it at the surface Delaunay balls' centres.
struct LfsSizeField {
    using FT = K::FT;
    using Point_3 = Point3;
    using Index = Domain::Index;
    const LfsOracle* lfs;
    const std::vector<Vec3>* singular;
    double scale, minSize, maxSize, floorSize, delta, fraction;
    FT operator()(const Point_3& p, const int, const Index&) const {
        const Vec3 x = toVec(p);
        double lower = floorSize;
        for (const Vec3& e : *singular)
            if ((x - e).norm() < delta) lower = minSize;
        return fraction * std::clamp(scale * lfs->lfs(x), lower, maxSize);
    }
};

double smallestAngleDeg(const Vec3& a, const Vec3& b, const Vec3& c) {
    auto angle = [](const Vec3& p, const Vec3& q, const Vec3& r) {
        const Vec3 u = q - p, v = r - p;
        return std::atan2(u.cross(v).norm(), u.dot(v)) * 180.0 / M_PI;
    };
    return std::min({angle(a, b, c), angle(b, c, a), angle(c, a, b)});
}

}  // namespace

Remesh remeshLimitSurface(const PatchBvh& bvh, const LfsOracle& lfs, const RemeshOptions& o,
                          const ProgressCallback& progress, const CancelToken* cancel) {
    checkEps(o.eps);
    if (!(o.facetAngle > 0 && o.facetAngle <= 30))
        throw InputError("facet angle " + std::to_string(o.facetAngle) + " outside (0, 30] degrees");
    if (!(o.sizeScale >= 0) || !std::isfinite(o.sizeScale)) throw InputError("size scale must be >= 0");
    checkRange(kTessellationLevel, o.domainLevel);
    const LimitSurface& s = bvh.surface();
    const double D = s.diameter();
    EpsSamplingOptions so;
    so.tolExp = o.tolExp;
    so.singularRadius = o.singularRadius;
    const double delta = singularRadius(so, D);

    Remesh out;
    out.eps = o.eps;
    out.sizeScale = o.sizeScale > 0 ? o.sizeScale : 0.9 * o.eps / (1 + o.eps);
    out.singularRadius = delta;

    // The polyhedral domain: a fine uniform tessellation (closed, outward).
    StageProgress stage("remesh: Delaunay refinement", 3, progress, cancel);
    const Tessellation fine = tessellate(s, o.domainLevel);
    SurfaceMesh domainMesh;
    {
        std::vector<SurfaceMesh::Vertex_index> vi;
        for (const auto& v : fine.vertices) vi.push_back(domainMesh.add_vertex(Point3(v.geom.p.x(), v.geom.p.y(), v.geom.p.z())));
        for (const Tri& t : fine.triangles) domainMesh.add_face(vi[t[0]], vi[t[1]], vi[t[2]]);
    }
    stage.step();
    Domain domain(domainMesh);
    const double minSize = o.minSize > 0 ? o.minSize : delta / 4, maxSize = o.maxSize > 0 ? o.maxSize : D / 4;
    std::vector<Vec3> singular;  // limit points of the singular EVs (vertex i of FINE is control vertex i)
    for (const ExtraordinaryVertex& ev : extraordinaryVertices(s.controlMesh()))
        if (ev.singular()) singular.push_back(fine.vertices[ev.vertex].geom.p);
    const double floorSize = 10 * tauMesh(D, o.tolExp);
    const LfsSizeField size{&lfs, &singular, out.sizeScale, minSize, maxSize, floorSize, delta, 1.0};
    const LfsSizeField distance{&lfs, &singular, out.sizeScale, minSize, maxSize, floorSize, delta, o.distanceFraction};
    namespace params = CGAL::parameters;
    const Criteria criteria(params::facet_angle = o.facetAngle, params::facet_size = size,
                            params::facet_distance = distance,
                            params::facet_topology = CGAL::FACET_VERTICES_ON_SAME_SURFACE_PATCH);
    const C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, params::no_perturb(), params::no_exude(),
                                              params::manifold());
    SurfaceMesh sm;
    CGAL::facets_in_complex_3_to_triangle_mesh(c3t3, sm);
    stage.step();
    if (sm.number_of_faces() == 0) throw InputError("remesh: Delaunay refinement produced no facets");

    RemeshQuality& q = out.quality;
    q.closed = CGAL::is_closed(sm);
    q.manifold = true;
    for (auto v : sm.vertices()) q.manifold &= !PMP::is_non_manifold_vertex(v, sm);
    if (q.closed && !PMP::is_outward_oriented(sm)) PMP::reverse_face_orientations(sm);
    q.outward = q.closed && PMP::is_outward_oriented(sm);

    // Every vertex onto the limit surface: the nearest point, found from the domain point.
    std::vector<SurfaceMesh::Vertex_index> verts(sm.vertices().begin(), sm.vertices().end());
    std::vector<EpsSample> samples(verts.size());
    ClosestPointOptions cp;
    cp.tauMesh = tauMesh(D, o.tolExp);
    cp.multiStart = 4;
    tbb::parallel_for(std::size_t(0), verts.size(), [&](std::size_t i) {
        const Vec3 p = toVec(sm.point(verts[i]));
        const SurfaceHit h = bvh.nearest(p, 0.05 * D, cp);
        EpsSample& e = samples[i];
        if (h.patch < 0) throw std::runtime_error("remesh: a vertex far from the limit surface");
        e = {h.patch, h.u, h.v, h.p, 0, 0.0};
    });
    for (std::size_t i = 0; i < verts.size(); ++i) {
        q.maxProjection = std::max(q.maxProjection, (samples[i].p - toVec(sm.point(verts[i]))).norm());
        sm.point(verts[i]) = Point3(samples[i].p.x(), samples[i].p.y(), samples[i].p.z());
    }
    q.selfIntersecting = PMP::does_self_intersect(sm);

    out.vertices.eps = o.eps;
    out.vertices.singularRadius = delta;
    out.vertices.samples = samples;
    std::vector<double> angles;
    for (auto f : sm.faces()) {
        Tri t{};
        int j = 0;
        for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) t[j++] = int(v.idx());
        out.vertices.triangles.push_back(t);
        angles.push_back(smallestAngleDeg(samples[t[0]].p, samples[t[1]].p, samples[t[2]].p));
    }
    std::sort(angles.begin(), angles.end());
    q.minAngleDeg = angles.front();
    q.angleQ01 = angles[std::size_t(0.01 * double(angles.size() - 1))];
    q.fractionAtLeast25 = double(angles.end() - std::lower_bound(angles.begin(), angles.end(), 25.0)) / double(angles.size());
    stage.step();
    stage.finish();
    return out;
}

RemeshBudgetFit fitRemeshBudget(const PatchBvh& bvh, const LfsOracle& lfs, long triangles, RemeshOptions o,
                                const ProgressCallback& progress, const CancelToken* cancel) {
    if (triangles < 1) throw InputError("triangle budget must be positive");
    RemeshBudgetFit fit;
    double scale = o.sizeScale > 0 ? o.sizeScale : 0.9 * o.eps / (1 + o.eps);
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
