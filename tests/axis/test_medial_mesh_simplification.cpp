// Medial-mesh simplification (medial/MedialMeshSimplification.h) against what it promises: the
// topology of the full mesh (Euler characteristic, components) and no crossing triangles at
// every target, a cycle that
// no contraction may close, and Q-MAT's quadric, whose optimum on a flat slab of equal spheres
// is any sphere of that slab: the simplified spheres must stay on it.
#include "AxisTestUtil.h"

#include "medialoop/medial/MedialEnvelope.h"
#include "medialoop/medial/MedialMesh.h"
#include "medialoop/medial/MedialMeshCheck.h"
#include "medialoop/medial/MedialMeshSimplification.h"

#include <gtest/gtest.h>

#include <set>

using namespace medialoop;
using namespace axistest;

namespace {

MedialMesh withEdges(MedialMesh m) {
    std::set<std::array<int, 2>> edges(m.edges.begin(), m.edges.end());
    for (const Tri& t : m.triangles)
        for (int i = 0; i < 3; ++i) edges.insert({std::min(t[i], t[(i + 1) % 3]), std::max(t[i], t[(i + 1) % 3])});
    m.edges.assign(edges.begin(), edges.end());
    m.foot.resize(m.centres.size());
    m.status.assign(m.centres.size(), SphereStatus::Converged);
    return m;
}

TEST(MedialMeshSimplification, KeepsTheTopologyOfTheSolid) {
    for (const auto& [shape, level] : {std::pair{"torus", 4}, std::pair{"eight400", 3}, std::pair{"bunny440", 4}}) {
        const AxisRun& run = sharedAxis(shape, level);
        const MedialMesh full = buildMedialMesh(run.spheres, MedialSide::Inner);
        const MedialMeshTopology before = medialMeshTopology(full);
        for (int target : {1000, 200, 50}) {
            MedialSimplificationOptions o;
            o.targetVertices = target;
            MedialSimplificationStatistics stats;
            const MedialMesh simple = simplifyMedialMesh(full, o, &stats);
            const MedialMeshTopology after = medialMeshTopology(simple);
            EXPECT_EQ(after.eulerCharacteristic, before.eulerCharacteristic) << shape << " " << target;
            EXPECT_EQ(after.components, before.components) << shape << " " << target;
            EXPECT_LE(after.vertices, std::max(target, before.vertices)) << shape << " " << target;
            if (target >= 200) {
                EXPECT_TRUE(stats.reachedTarget) << shape << " " << target;
            }
            for (double r : simple.radii) ASSERT_GT(r, 0) << shape;
            // Before contractions were tested against the grid, bunny440 at 1,000 had 103 pairs.
            EXPECT_EQ(medialMeshSelfIntersections(simple), 0) << shape << " " << target;
        }
    }
}

TEST(MedialMeshSimplification, TheLinkConditionKeepsACycleOpen) {
    // Three edges around no triangle: any contraction would fill the hole (chi 0 -> 1).
    MedialMesh cycle;
    cycle.centres = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    cycle.radii = {0.1, 0.1, 0.1};
    cycle.edges = {{0, 1}, {0, 2}, {1, 2}};
    cycle = withEdges(cycle);
    MedialSimplificationOptions o;
    o.targetVertices = 1;
    MedialSimplificationStatistics stats;
    const MedialMesh out = simplifyMedialMesh(cycle, o, &stats);
    EXPECT_EQ(out.centres.size(), 3u);
    EXPECT_FALSE(stats.reachedTarget);
    EXPECT_GT(stats.refusedByLink, 0);
    EXPECT_EQ(medialMeshTopology(out).eulerCharacteristic, 0);
}

TEST(MedialMeshSimplification, SpheresOfAFlatSlabStayOnIt) {
    // A 12 x 12 grid of spheres of radius 0.3 in the plane z = 0.5: the slab between z = 0.2 and
    // z = 0.8, whose tangent planes every sphere (x, y, 0.5, 0.3) touches.
    MedialMesh slab;
    const int n = 12;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            slab.centres.emplace_back(i * 0.1 + 0.01 * ((i * 7 + j * 3) % 5), j * 0.1, 0.5);
            slab.radii.push_back(0.3);
        }
    for (int j = 0; j + 1 < n; ++j)
        for (int i = 0; i + 1 < n; ++i) {
            const int a = j * n + i;
            slab.triangles.push_back({a, a + 1, a + n + 1});
            slab.triangles.push_back({a, a + n, a + n + 1});
        }
    for (Tri& t : slab.triangles) std::sort(t.begin(), t.end());
    slab = withEdges(slab);
    MedialSimplificationOptions o;
    o.targetVertices = 20;
    const MedialMesh out = simplifyMedialMesh(slab, o);
    EXPECT_EQ(int(out.centres.size()), 20);
    for (std::size_t v = 0; v < out.centres.size(); ++v) {
        EXPECT_NEAR(out.centres[v].z(), 0.5, 1e-9);
        EXPECT_NEAR(out.radii[v], 0.3, 1e-9);
    }
    EXPECT_EQ(medialMeshTopology(out).eulerCharacteristic, 1);
}

TEST(MedialEnvelope, TheFullMeshsEnvelopeReconstructsTheSurface) {
    // Against the surface's own level-8 samples: the balls touch the surface at their feet, so
    // the error is the gaps between neighbouring balls; a mesh that lost its sheets (a graph
    // through the solid) leaves gaps of the solid's thickness.
    const AxisRun& run = sharedAxis("bunny440", 4);
    const MedialMesh full = buildMedialMesh(run.spheres, MedialSide::Inner);
    const EnvelopeError e = medialEnvelopeError(full, *run.surface, 8, MedialSide::Inner);
    EXPECT_LT(e.hausdorff, 0.01);
    EXPECT_LT(e.meanSurfaceToEnvelope, 0.002);
}

TEST(MedialEnvelope, MatchesABruteForceOverTheBalls) {
    // The vertices alone (no edges, no triangles): the envelope is their balls, and the error
    // is min over them of |x - c| - r at every level-6 sample, by brute force.
    const AxisRun& run = sharedAxis("bunny440", 4);
    MedialMesh balls = buildMedialMesh(run.spheres, MedialSide::Inner);
    balls.edges.clear();
    balls.triangles.clear();
    const EnvelopeError e = medialEnvelopeError(balls, *run.surface, 6, MedialSide::Inner);
    const Tessellation samples = tessellate(*run.surface, 6);
    double worst = 0, sum = 0;
    for (const auto& s : samples.vertices) {
        double d = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < balls.centres.size(); ++i) d = std::min(d, (s.geom.p - balls.centres[i]).norm() - balls.radii[i]);
        worst = std::max(worst, std::abs(d));
        sum += std::abs(d);
    }
    const double D = run.surface->diameter();
    EXPECT_EQ(e.surfaceSamples, long(samples.vertices.size()));
    EXPECT_NEAR(e.surfaceToEnvelope, worst / D, 1e-12);
    EXPECT_NEAR(e.meanSurfaceToEnvelope, sum / double(samples.vertices.size()) / D, 1e-12);
}

}  // namespace
