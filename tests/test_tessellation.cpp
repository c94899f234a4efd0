// Uniform tessellation of the limit surface: a closed, manifold, outward-oriented mesh with
// the documented vertex count and order, no duplicated samples, and every vertex's stored
// geometry equal to the surface evaluated at its stored (patch, u, v). Also checks that the
// committed control meshes (assets/) are valid and their limit surfaces do not
// self-intersect.
#include "TestUtil.h"

#include "medialoop/base/Errors.h"
#include "medialoop/surface/LimitSurface.h"
#include "medialoop/mesh/MeshValidation.h"
#include "medialoop/mesh/ShapeGenerators.h"
#include "medialoop/surface/Tessellation.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <numeric>

using namespace medialoop;
using namespace mltest;

namespace {

std::vector<NamedMesh> tessellationMeshes() {
    return {{"torus", makeTorus(3, 1, 8, 6)},
            {"cuboid", makeCuboid(2, 1, 1)},
            {"blob-closed (CGAL)", loadControlMesh(cgalMesh("blob-closed.off")).mesh},
            {"eight400 (decimated CGAL)", loadControlMesh(asset("eight400.off")).mesh}};
}

LimitSurface::Options fastOptions() {
    LimitSurface::Options o;
    return o;
}

// Number of pairs of vertices closer than TOL (sweep over x-sorted vertices).
int nearDuplicatePairs(const std::vector<Vec3>& pts, double tol) {
    std::vector<int> order(pts.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return pts[a].x() < pts[b].x(); });
    int pairs = 0;
    for (std::size_t i = 0; i < order.size(); ++i)
        for (std::size_t j = i + 1; j < order.size() && pts[order[j]].x() - pts[order[i]].x() <= tol; ++j)
            if ((pts[order[j]] - pts[order[i]]).norm() <= tol) ++pairs;
    return pairs;
}

double signedVolume(const std::vector<Vec3>& p, const std::vector<Tri>& tris) {
    double v = 0;
    for (const Tri& t : tris) v += p[t[0]].dot(p[t[1]].cross(p[t[2]]));
    return v / 6;
}

TEST(Tessellation, ClosedManifoldWithExactCountsAndNoDuplicates) {
    for (const auto& [name, control] : tessellationMeshes()) {
        LimitSurface surface(control, fastOptions());
        const double D = surface.diameter();
        const int V = int(control.points.size()), E = undirectedEdgeCount(control), F = int(control.faces.size());
        const std::vector<Vec3> lim = limitPoints(control);
        for (int l : {1, 2, 5, 8}) {
            SCOPED_TRACE(name + " l=" + std::to_string(l));
            const Tessellation t = tessellate(surface, l);
            const TriMesh m = t.mesh();
            EXPECT_EQ(int(t.vertices.size()), V + E * (l - 1) + F * (l - 1) * (l - 2) / 2);
            EXPECT_EQ(int(t.triangles.size()), F * l * l);
            EXPECT_EQ(t.trianglePatch.size(), t.triangles.size());
            EXPECT_EQ(checkClosedManifold(m), "");
            EXPECT_EQ(badEdgeCount(t.triangles), 0);
            // Euler characteristic of the tessellation equals that of the control mesh.
            EXPECT_EQ(int(t.vertices.size()) - undirectedEdgeCount(m) + int(t.triangles.size()), V - E + F);
            EXPECT_EQ(nearDuplicatePairs(m.points, 1e-9 * D), 0);
            // Outward like the control mesh.
            EXPECT_GT(signedVolume(m.points, m.faces), 0);
            EXPECT_GT(signedVolume(control.points, control.faces), 0);

            double worstStored = 0;
            for (std::size_t i = 0; i < t.vertices.size(); ++i) {
                const SurfaceSample& s = t.vertices[i];
                ASSERT_GE(s.patch, 0);
                ASSERT_LT(s.patch, surface.numPatches());
                const SurfacePoint e = surface.evaluate(s.patch, s.u, s.v);
                const double err = std::max({(e.p - s.geom.p).norm(), (e.du - s.geom.du).norm(),
                                             (e.dv - s.geom.dv).norm(), (e.duu - s.geom.duu).norm()});
                worstStored = std::max(worstStored, err);
            }
            EXPECT_LE(worstStored, 1e-14 * D);
            // Canonical order: vertex i < V is the limit point of control vertex i.
            for (int i = 0; i < V; ++i) EXPECT_LE((t.vertices[i].geom.p - lim[i]).norm(), 1e-12 * D) << "vertex " << i;
            // Every patch's local samples map to global vertices at the same surface point,
            // whichever patch evaluated them; and the triangles of a patch lie on it.
            double worstShared = 0;
            for (int k = 0; k < surface.numPatches(); ++k)
                for (std::size_t i = 0; i < t.patchUV[k].size(); ++i) {
                    const Vec2& uv = t.patchUV[k][i];
                    const Vec3 p = surface.position(k, uv.x(), uv.y());
                    worstShared = std::max(worstShared, (p - t.vertices[t.patchVertexIds[k][i]].geom.p).norm());
                }
            EXPECT_LE(worstShared, 1e-12 * D);
            for (std::size_t f = 0; f < t.triangles.size(); ++f) {
                const int k = t.trianglePatch[f];
                const auto& ids = t.patchVertexIds[k];
                for (int v : t.triangles[f]) ASSERT_NE(std::find(ids.begin(), ids.end(), v), ids.end());
            }
        }
    }
}

// The vertex normals (du x dv) agree with the outward orientation of the triangles: same
// hemisphere as every incident triangle's normal (on coarse, strongly curved meshes such as
// blob-closed the angle reaches ~75 degrees at l = 4).
TEST(Tessellation, NormalsPointOutward) {
    for (const auto& [name, control] : tessellationMeshes()) {
        SCOPED_TRACE(name);
        LimitSurface surface(control, fastOptions());
        const Tessellation t = tessellate(surface, 4);
        const std::vector<Vec3> n = t.normals();
        const TriMesh m = t.mesh();
        int disagree = 0;
        double worst = 1;
        for (const Tri& tri : m.faces) {
            const Vec3 fn = (m.points[tri[1]] - m.points[tri[0]]).cross(m.points[tri[2]] - m.points[tri[0]]).normalized();
            for (int v : tri) {
                EXPECT_NEAR(n[v].norm(), 1.0, 1e-12);
                worst = std::min(worst, fn.dot(n[v]));
                if (fn.dot(n[v]) <= 0) ++disagree;
            }
        }
        EXPECT_EQ(disagree, 0) << "worst cosine " << worst;
    }
}

TEST(Tessellation, DomainTessellationIsUniform) {
    for (int l : {1, 2, 3, 8}) {
        std::vector<Vec2> uv;
        std::vector<Tri> tris;
        tessellateDomain(l, uv, tris);
        EXPECT_EQ(int(uv.size()), (l + 1) * (l + 2) / 2);
        EXPECT_EQ(int(tris.size()), l * l);
        double area = 0;
        for (const Tri& t : tris) {
            const Vec2 a = uv[t[1]] - uv[t[0]], b = uv[t[2]] - uv[t[0]];
            const double cross = a.x() * b.y() - a.y() * b.x();
            // Counter-clockwise, all the same size. (Bfr computes the centre of the rate-3
            // tessellation in single precision, hence 1e-7.)
            EXPECT_NEAR(cross, 1.0 / (l * l), 1e-7);
            area += cross / 2;
        }
        EXPECT_NEAR(area, 0.5, 1e-12);
        for (const Vec2& p : uv) {
            // On the grid k/l, inside T.
            EXPECT_NEAR(p.x() * l, std::round(p.x() * l), 1e-7);
            EXPECT_NEAR(p.y() * l, std::round(p.y() * l), 1e-7);
            EXPECT_LE(p.x() + p.y(), 1 + 1e-12);
        }
    }
}

TEST(Tessellation, RejectsBadLevels) {
    LimitSurface surface(makeCuboid(1, 1, 1), fastOptions());
    EXPECT_THROW(tessellate(surface, 0), InputError);
    EXPECT_THROW(tessellate(surface, 513), InputError);
}

TEST(Tessellation, CancelTokenStopsTessellation) {
    LimitSurface surface(makeTorus(3, 1, 16, 8), fastOptions());
    CancelToken cancel;
    cancel.cancel();
    EXPECT_THROW(tessellate(surface, 4, {}, &cancel), Cancelled);
}

// The committed control meshes: small, valid, closed manifold single components whose
// control polygon and level-8 limit surface tessellation do not self-intersect.
TEST(Assets, ValidAndFreeOfSelfIntersections) {
    using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
    namespace PMP = CGAL::Polygon_mesh_processing;
    int count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(MEDIALOOP_ASSETS_DIR)) {
        if (entry.path().extension() != ".off") continue;
        ++count;
        SCOPED_TRACE(entry.path().filename().string());
        EXPECT_LT(std::filesystem::file_size(entry.path()), 100u * 1024u);
        const ValidatedMesh vm = loadControlMesh(entry.path().string());
        EXPECT_TRUE(vm.warnings.empty());
        EXPECT_GE(vm.stats.faces, 380);
        EXPECT_LE(vm.stats.faces, 800);
        LimitSurface surface(vm.mesh, fastOptions());
        const Tessellation t = tessellate(surface, 8);
        for (const TriMesh& m : {vm.mesh, t.mesh()}) {
            std::vector<Kernel::Point_3> pts;
            for (const Vec3& p : m.points) pts.emplace_back(p.x(), p.y(), p.z());
            std::vector<std::vector<std::size_t>> polys;
            for (const Tri& f : m.faces) polys.push_back({std::size_t(f[0]), std::size_t(f[1]), std::size_t(f[2])});
            CGAL::Surface_mesh<Kernel::Point_3> sm;
            PMP::polygon_soup_to_polygon_mesh(pts, polys, sm);
            EXPECT_FALSE(PMP::does_self_intersect(sm)) << m.faces.size() << " triangles";
        }
    }
    EXPECT_GE(count, 4);
    EXPECT_TRUE(std::filesystem::exists(asset("hand480.off")));  // the default mesh
}

}  // namespace
