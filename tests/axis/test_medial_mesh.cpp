// The clean medial mesh (medial/MedialMesh.h, issue 25) against the facts it must have: the
// solid's topology (chi = 1 - g, one component) on shapes of genus 0, 1 and 2, no crossing
// triangles (decided exactly, by a checker that is itself tested on crossings made by hand),
// vertices that are the side's medial spheres, and interpolated spheres inside the shape,
// measured against a dense tessellation of the limit surface (not the spheres' own search).
#include "AxisTestUtil.h"

#include "medialoop/medial/MedialMesh.h"
#include "medialoop/medial/MedialMeshCheck.h"
#include "medialoop/medial/MedialEnvelope.h"
#include "medialoop/medial/MedialMeshPruning.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>

#include <gtest/gtest.h>

#include <set>

using namespace medialoop;
using namespace axistest;

namespace {

Tri sortedTri(Tri t) {
    std::sort(t.begin(), t.end());
    return t;
}

struct Case {
    const char* shape;
    int level;
    int genus;
};

class MedialMeshTopologyTest : public ::testing::TestWithParam<Case> {};

TEST_P(MedialMeshTopologyTest, InnerMeshHasTheSolidsTopologyAndNoCrossings) {
    const Case c = GetParam();
    const AxisRun& run = sharedAxis(c.shape, c.level);
    MedialMeshStatistics stats;
    const MedialMesh mesh = buildMedialMesh(run.spheres, MedialSide::Inner, &stats);
    const MedialMeshTopology t = medialMeshTopology(mesh);
    EXPECT_EQ(t.eulerCharacteristic, 1 - c.genus) << c.shape;
    EXPECT_EQ(t.components, 1) << c.shape;
    EXPECT_EQ(t.tetrahedra, 0) << c.shape;
    EXPECT_EQ(medialMeshSelfIntersections(mesh), 0) << c.shape;
    // A medial mesh, not a graph: the collapses must not erode the sheets (the first version
    // kept 3 triangles of bunny440's 6,544 vertices).
    EXPECT_GT(t.triangles, t.vertices) << c.shape;
    EXPECT_GT(stats.collapsedTetrahedra, 0) << c.shape;  // the power shape is not flat by itself
}

INSTANTIATE_TEST_SUITE_P(Shapes, MedialMeshTopologyTest,
                         ::testing::Values(Case{"bunny440", 4, 0}, Case{"torus", 4, 1}, Case{"eight400", 3, 2},
                                           Case{"knot640", 3, 1}),
                         [](const auto& info) { return std::string(info.param.shape); });

TEST(MedialMesh, VerticesAreTheSidesSpheresAndTrianglesStayInside) {
    const AxisRun& run = sharedAxis("bunny440", 4);
    const MedialMesh mesh = buildMedialMesh(run.spheres, MedialSide::Inner);
    ASSERT_FALSE(mesh.triangles.empty());
    for (std::size_t i = 0; i < mesh.centres.size(); ++i) {
        const MedialSphere& s = run.spheres.inner[std::size_t(mesh.foot[i])];
        ASSERT_EQ(mesh.centres[i], s.centre);
        ASSERT_EQ(mesh.radii[i], s.radius);
        ASSERT_NE(s.status, SphereStatus::Unbounded);
    }
    // Distances to a level-16 tessellation of the limit surface, whose chords sag inside the
    // convex parts by up to ~2e-4 D at the ears: the vertices' balls seem to poke out that much.
    using K = CGAL::Exact_predicates_inexact_constructions_kernel;
    const Tessellation dense = tessellate(*run.surface, 16);
    std::vector<K::Triangle_3> triangles;
    auto pt = [](const Vec3& v) { return K::Point_3(v.x(), v.y(), v.z()); };
    for (const Tri& t : dense.triangles)
        triangles.emplace_back(pt(dense.vertices[std::size_t(t[0])].geom.p), pt(dense.vertices[std::size_t(t[1])].geom.p),
                               pt(dense.vertices[std::size_t(t[2])].geom.p));
    using Primitive = CGAL::AABB_triangle_primitive<K, std::vector<K::Triangle_3>::const_iterator>;
    CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>> tree(triangles.begin(), triangles.end());
    tree.accelerate_distance_queries();
    const double D = run.surface->diameter();
    double worstVertex = 0, worstTriangle = 0;
    for (std::size_t i = 0; i < mesh.centres.size(); ++i)
        worstVertex = std::max(worstVertex, mesh.radii[i] - std::sqrt(tree.squared_distance(pt(mesh.centres[i]))));
    // The interpolated sphere at the centroid of each triangle: its ball pokes out of the
    // solid by r - d. A sheet triangle spans neighbouring balls and pokes out little; a fin
    // across the solid would poke out by its length.
    for (const Tri& t : mesh.triangles) {
        Vec3 c = Vec3::Zero();
        double r = 0;
        for (int k : t) {
            c += mesh.centres[std::size_t(k)] / 3;
            r += mesh.radii[std::size_t(k)] / 3;
        }
        worstTriangle = std::max(worstTriangle, r - std::sqrt(tree.squared_distance(pt(c))));
    }
    std::printf("bunny440 l=4: worst ball out %.3g D, worst centroid ball out %.3g D\n", worstVertex / D, worstTriangle / D);
    EXPECT_LT(worstVertex / D, 5e-4);
    EXPECT_LT(worstTriangle / D, 5e-3);  // measured 1.7e-3 D
}

TEST(MedialMesh, OuterMeshHasNoUnboundedSphereAndNoCrossings) {
    const AxisRun& run = sharedAxis("torus", 4);
    const MedialMesh mesh = buildMedialMesh(run.spheres, MedialSide::Outer);
    for (std::size_t i = 0; i < mesh.centres.size(); ++i) ASSERT_NE(mesh.status[i], SphereStatus::Unbounded);
    EXPECT_GT(mesh.triangles.size(), 0u);  // the disk spanning the torus' hole
    EXPECT_EQ(medialMeshSelfIntersections(mesh), 0);
}

TEST(MedialMesh, SameSpheresGiveTheSameMesh) {
    const AxisRun& run = sharedAxis("torus", 4);
    const MedialSpheres copy = run.spheres;  // other addresses: nothing may hang on the memory layout
    const MedialMesh a = buildMedialMesh(run.spheres, MedialSide::Inner);
    const MedialMesh b = buildMedialMesh(copy, MedialSide::Inner);
    EXPECT_EQ(a.triangles, b.triangles);
    EXPECT_EQ(a.edges, b.edges);
}

// The checker, on triangles placed by hand: it must see crossings (else every 0 above says
// nothing) and must not count what triangles of a complex share.
MedialMesh handMesh(std::vector<Vec3> points, std::vector<Tri> triangles) {
    MedialMesh m;
    m.centres = std::move(points);
    m.radii.assign(m.centres.size(), 1.0);
    m.triangles = std::move(triangles);
    std::set<std::array<int, 2>> edges;
    for (const Tri& t : m.triangles)
        for (int i = 0; i < 3; ++i) edges.insert({std::min(t[i], t[(i + 1) % 3]), std::max(t[i], t[(i + 1) % 3])});
    m.edges.assign(edges.begin(), edges.end());
    return m;
}

TEST(MedialMeshSelfIntersections, SeesCrossingsAndNotSharedFaces) {
    // Two triangles piercing each other, no vertex shared.
    EXPECT_EQ(medialMeshSelfIntersections(handMesh({{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0.5, 0.5, -1}, {0.5, 0.5, 1}, {3, 3, 0}},
                                                   {{0, 1, 2}, {3, 4, 5}})),
              1);
    // Sharing an edge: a fold out of the plane is fine, two coplanar triangles on the same side
    // overlap.
    EXPECT_EQ(medialMeshSelfIntersections(handMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0.5}}, {{0, 1, 2}, {0, 1, 3}})), 0);
    EXPECT_EQ(medialMeshSelfIntersections(handMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.5, 2, 0}}, {{0, 1, 2}, {0, 1, 3}})), 1);
    // Sharing one vertex: apart, or one passing through the other.
    EXPECT_EQ(medialMeshSelfIntersections(handMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0.2}},
                                                   {{0, 1, 2}, {0, 3, 4}})),
              0);
    EXPECT_EQ(medialMeshSelfIntersections(handMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, -1}, {0.3, 0.3, 1}},
                                                   {{0, 1, 2}, {0, 3, 4}})),
              1);
    // A junction: three sheets on one edge.
    EXPECT_EQ(medialMeshSelfIntersections(handMesh({{0, 0, 0}, {0, 0, 1}, {1, 0, 0.5}, {-1, 1, 0.5}, {-1, -1, 0.5}},
                                                   {{0, 1, 2}, {0, 1, 3}, {0, 1, 4}})),
              0);
    const MedialMeshTopology t =
        medialMeshTopology(handMesh({{0, 0, 0}, {0, 0, 1}, {1, 0, 0.5}, {-1, 1, 0.5}, {-1, -1, 0.5}}, {{0, 1, 2}, {0, 1, 3}, {0, 1, 4}}));
    EXPECT_EQ(t.nonManifoldEdges, 1);
    EXPECT_EQ(t.rimEdges, 6);
    EXPECT_EQ(t.eulerCharacteristic, 5 - 7 + 3);
}

}  // namespace

namespace {
TEST(MedialMeshPruning, RemovesOnlySmallAnglesAndKeepsTheTopology) {
    for (const char* shape : {"hand480", "eight400"}) {
        const AxisRun& run = sharedAxis(shape, 3);
        const MedialMesh full = buildMedialMesh(run.spheres, MedialSide::Inner);
        const std::vector<double> chord = medialAngles(full, run.foot, run.spheres, MedialSide::Inner);
        const double lambda = 30;  // degrees
        MedialPruningStatistics stats;
        const MedialMesh pruned = pruneMedialMesh(full, chord, lambda, &stats);
        const MedialMeshTopology before = medialMeshTopology(full), after = medialMeshTopology(pruned);
        EXPECT_EQ(after.eulerCharacteristic, before.eulerCharacteristic) << shape;
        EXPECT_EQ(after.components, before.components) << shape;
        EXPECT_GT(stats.triangles, 0) << shape;
        EXPECT_LT(after.rimEdges, before.rimEdges) << shape;  // the fins go
        // Every vertex, edge and triangle with a chord of lambda or more stays.
        std::set<int> kept(pruned.foot.begin(), pruned.foot.end());
        std::set<Tri> keptTriangles;
        for (const Tri& t : pruned.triangles)
            keptTriangles.insert(sortedTri({pruned.foot[std::size_t(t[0])], pruned.foot[std::size_t(t[1])], pruned.foot[std::size_t(t[2])]}));
        for (std::size_t v = 0; v < full.centres.size(); ++v)
            if (chord[v] >= lambda) {
                ASSERT_TRUE(kept.count(full.foot[v])) << shape;
            }
        for (const Tri& t : full.triangles) {
            if (chord[std::size_t(t[0])] < lambda && chord[std::size_t(t[1])] < lambda && chord[std::size_t(t[2])] < lambda) continue;
            ASSERT_TRUE(keptTriangles.count(
                sortedTri({full.foot[std::size_t(t[0])], full.foot[std::size_t(t[1])], full.foot[std::size_t(t[2])]})))
                << shape;
        }
    }
}
}  // namespace

namespace {
TEST(MedialMeshPruning, FinsGoAndTheSheetsAndTheirEnvelopeStay) {
    // Before: 2,193 "junction" edges on hand480 at l = 4 where its medial axis has a few curves
    // of them; the fins the collapses leave standing on the sheets made them.
    const AxisRun& run = sharedAxis("hand480", 3);
    const MedialMesh full = buildMedialMesh(run.spheres, MedialSide::Inner);
    MedialPruningStatistics stats;
    const MedialMesh clean = removeFins(full, kFinTriangles, &stats);
    const MedialMeshTopology before = medialMeshTopology(full), after = medialMeshTopology(clean);
    EXPECT_EQ(after.eulerCharacteristic, before.eulerCharacteristic);
    EXPECT_EQ(after.components, before.components);
    EXPECT_GT(stats.triangles, 0);
    EXPECT_LT(3 * after.nonManifoldEdges, before.nonManifoldEdges)
        << before.nonManifoldEdges << " -> " << after.nonManifoldEdges;
    EXPECT_EQ(medialMeshSelfIntersections(clean), 0);
    // The envelope against the surface's own level-8 samples hardly changes: fins are small.
    const EnvelopeError a = medialEnvelopeError(full, *run.surface, 8, MedialSide::Inner);
    const EnvelopeError b = medialEnvelopeError(clean, *run.surface, 8, MedialSide::Inner);
    EXPECT_LT(b.hausdorff, 1.5 * a.hausdorff + 1e-4) << a.hausdorff << " -> " << b.hausdorff;
}
}  // namespace
