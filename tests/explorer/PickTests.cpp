// The pick across reruns and through the clipping plane (layers/Scene, PickAnchor): a foot
// point picked at level l stays at its place on the surface after a rerun at another level
// (it used to stay at its vertex index, on another part of the shape); with the clipping
// plane on, a ray through the cut picks the first surface the eye sees, not nothing.
#include "Contexts.h"
#include "Model.h"
#include "Renderer.h"
#include "layers/Scene.h"

#include "medialoop/mesh/MeshIO.h"
#include "medialoop/mesh/ShapeGenerators.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

using namespace medialoop;
namespace fs = std::filesystem;

namespace {

// The cuboid of the screenshot tests: 2 x 1 x 1 around the origin.
std::string cuboidPath() {
    const fs::path dir = fs::path(SCREENSHOT_OUT_DIR);
    fs::create_directories(dir);
    const fs::path p = dir / "pick-cuboid.obj";
    writeObj(p.string(), makeCuboid(2, 1, 1));
    return p.string();
}

std::shared_ptr<const PipelineResult> run(int level) {
    PipelineParams p;
    p.meshPath = cuboidPath();
    p.level = level;
    p.displayLevel = 5;
    p.computeSampling = false;
    p.useCache = false;
    explorer::Model m;
    m.runSync(p);
    auto r = m.result();
    EXPECT_TRUE(r && r->foot && r->display && r->error.empty());
    return r;
}

// Layers upload to GL in Scene::rebuild: a small OSMesa context.
struct PickTest : ::testing::Test {
    explorer::HeadlessContext gl{64, 64};
};

}  // namespace

TEST_F(PickTest, APickKeepsItsSurfacePositionAcrossARerunAtAnotherLevel) {
    const auto coarse = run(3), fine = run(6);
    ASSERT_TRUE(coarse && fine);
    explorer::Scene scene;
    scene.rebuild(*coarse);
    // A foot vertex away from the control vertices (those come first in both levels).
    const int v = int(coarse->foot->vertices.size()) - 7;
    scene.pick(*coarse, v);
    ASSERT_EQ(scene.pickedVertex(), v);
    const SurfaceSample before = coarse->foot->vertices[std::size_t(v)];

    scene.rebuild(*fine);
    const int w = scene.pickedVertex();
    ASSERT_GE(w, 0) << "the pick was dropped by the rerun";
    const SurfaceSample after = fine->foot->vertices[std::size_t(w)];
    // Level 6 (6 segments per patch edge) refines level 3's grid: the same (patch, u, v)
    // exists, at the same point.
    EXPECT_EQ(after.patch, before.patch);
    EXPECT_NEAR(after.u, before.u, 1e-12);
    EXPECT_NEAR(after.v, before.v, 1e-12);
    EXPECT_LT((after.geom.p - before.geom.p).norm(), 1e-9);
    // Vertex index v at level 6 is somewhere else (what the pick did before).
    EXPECT_GT((fine->foot->vertices[std::size_t(v)].geom.p - before.geom.p).norm(), 0.05);

    // And back to the coarse level: the same vertex again.
    scene.rebuild(*coarse);
    EXPECT_EQ(scene.pickedVertex(), v);
}

TEST_F(PickTest, APickNotOnTheNewGridGoesToTheNearestFootPoint) {
    const auto fine = run(6), coarse = run(3);
    explorer::Scene scene;
    scene.rebuild(*fine);
    // A level-6 vertex that is not a level-3 grid point (odd grid index in u).
    int v = -1;
    for (std::size_t i = 0; i < fine->foot->vertices.size() && v < 0; ++i) {
        const SurfaceSample& s = fine->foot->vertices[i];
        const double g = 6.0;  // segments per patch edge
        if (std::abs(s.u * g - std::round(s.u * g)) < 1e-9 && int(std::round(s.u * g)) % 2 == 1 && s.v > 0.2)
            v = int(i);
    }
    ASSERT_GE(v, 0);
    scene.pick(*fine, v);
    scene.rebuild(*coarse);
    const int w = scene.pickedVertex();
    ASSERT_GE(w, 0);
    const Vec3 p = fine->foot->vertices[std::size_t(v)].geom.p;
    double nearest = 1e300;
    for (const SurfaceSample& s : coarse->foot->vertices) nearest = std::min(nearest, (s.geom.p - p).norm());
    EXPECT_NEAR((coarse->foot->vertices[std::size_t(w)].geom.p - p).norm(), nearest, 1e-12);
}

TEST_F(PickTest, ARayThroughTheClippedAwayPartHitsTheSurfaceBehindTheCut) {
    const auto r = run(3);
    explorer::Scene scene;
    scene.rebuild(*r);
    // Along -x through the centre: the first hit is the +x end of the cuboid.
    const glm::vec3 o(10.0f, 0.02f, 0.03f), d(-1.0f, 0.0f, 0.0f);
    const auto front = scene.raycast(*r, o, d);
    ASSERT_TRUE(front);
    EXPECT_GT(front->x, 0.5f);
    // Keep x <= 0 (n = (-1, 0, 0), w = 0): the +x end is cut away; the ray goes on through the
    // hollow inside to the -x end, which the eye sees through the cut.
    const auto back = scene.raycast(*r, o, d, glm::vec4(-1.0f, 0.0f, 0.0f, 0.0f));
    ASSERT_TRUE(back) << "a click through the cut picked nothing";
    EXPECT_LT(back->x, -0.5f);
    // A plane that keeps nothing on the ray: no hit.
    EXPECT_FALSE(scene.raycast(*r, o, d, glm::vec4(0.0f, 0.0f, 1.0f, -5.0f)));
}
