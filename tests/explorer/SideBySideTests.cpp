// One scene per run (issue 23, items 1 and 2): in side by side each run's scene has its own
// state (its run's approx level and Gregory caps, its ball count, its pick), only the camera
// and the colour ranges are shared; B's scene follows the paired comparison also when side by
// side is ticked after the runs; a comparison of other parameters (an older B) is never paired
// with A; the comparison runs only while its box is ticked; lfs A - B appears after a level
// change and Run. Real runs on the cuboid, rendered into an offscreen target.
#include "Contexts.h"
#include "Explorer.h"
#include "OffscreenTarget.h"

#include "medialoop/mesh/MeshIO.h"
#include "medialoop/mesh/ShapeGenerators.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <thread>

using namespace medialoop;
namespace fs = std::filesystem;

namespace {

explorer::ExplorerOptions cuboidRun() {
    const fs::path dir = fs::path(SCREENSHOT_OUT_DIR);
    fs::create_directories(dir);
    const fs::path mesh = dir / "sbs-cuboid.obj";
    writeObj(mesh.string(), makeCuboid(2, 1, 1));
    explorer::ExplorerOptions o;
    o.meshPath = mesh.string();
    o.params.level = 3;
    o.params.computeSampling = false;
    o.params.useCache = false;
    o.displayLevel = 5;
    return o;
}

constexpr int kW = 480, kH = 240;

struct Frame {
    std::vector<unsigned char> rgba;
    // Pixels of the half (0 left, 1 right) whose colour is near C.
    int count(int half, const glm::vec3& c, float tol = 0.12f) const {
        int n = 0;
        for (int y = 0; y < kH; ++y)
            for (int x = half * kW / 2 + 2; x < (half + 1) * kW / 2 - 2; ++x) {
                const unsigned char* p = &rgba[4 * std::size_t(y * kW + x)];
                if (std::abs(p[0] / 255.0f - c.r) < tol && std::abs(p[1] / 255.0f - c.g) < tol &&
                    std::abs(p[2] / 255.0f - c.b) < tol)
                    ++n;
            }
        return n;
    }
    // Reddish and bluish pixels of a half (the diverging map's two sides).
    int signed_(int half, bool red) const {
        int n = 0;
        for (int y = 0; y < kH; ++y)
            for (int x = half * kW / 2 + 2; x < (half + 1) * kW / 2 - 2; ++x) {
                const unsigned char* p = &rgba[4 * std::size_t(y * kW + x)];
                const int r = p[0], b = p[2];
                if (red ? r > b + 40 : b > r + 40) ++n;
            }
        return n;
    }
};

Frame renderFrame(explorer::Explorer& app) {
    explorer::OffscreenTarget target(kW, kH, 0);
    target.bind();
    app.showUi = false;
    app.renderScene(kW, kH);
    glFinish();
    Frame f;
    f.rgba = target.read(false);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return f;
}

const glm::vec3 kGreen(0.0f, 0.9f, 0.35f);  // the gregory layer's colour

std::string surfaceLegend(const explorer::Scene& s) {
    const auto l = s.find("surface")->legends();
    if (l.empty()) return "(none)";
    return l[0].note.empty() ? l[0].title : "note: " + l[0].note;
}

// The window's loop without the window: until both workers are done and shown.
void settle(explorer::Explorer& app) {
    const auto start = std::chrono::steady_clock::now();
    while (std::chrono::steady_clock::now() - start < std::chrono::seconds(240)) {
        app.tick();
        app.syncWithModel();
        app.ensureComparison();
        if (!app.model.busy() && !app.comparison.busy() && !app.animating()) {
            app.syncWithModel();
            return;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ADD_FAILURE() << "the runs did not finish";
}

}  // namespace

// Ticked after both runs finished (and after an earlier side-by-side of another B): B's half
// shows B's own caps (a = 6, small) while A's are those of a = 2; it showed an old B's state.
TEST(SideBySide, TickedAfterTheRunsEachHalfShowsItsOwnRunsCaps) {
    explorer::HeadlessContext gl(16, 16);
    explorer::ExplorerOptions o = cuboidRun();
    o.params.approxLevelSmooth = 2;
    o.compare = true;
    o.compareWith = explorer::parseComparisonSpec("approx-level=4");
    explorer::Explorer app(o);
    app.scene.applyLayerList("surface,gregory");
    app.initGl();
    // First a side-by-side of B at a = 4, then side by side off, B at a = 6 and Run.
    app.opt.sideBySide = true;
    app.runPipeline(true);
    app.syncWithModel();
    renderFrame(app);
    ASSERT_TRUE(app.splitView());
    app.opt.sideBySide = false;
    app.opt.compareWith = explorer::parseComparisonSpec("approx-level=6");
    app.runPipeline(true);
    app.syncWithModel();
    EXPECT_FALSE(app.splitView());
    app.opt.sideBySide = true;  // ticked now: no new result arrives
    const Frame f = renderFrame(app);
    ASSERT_TRUE(app.splitView()) << "B's scene built from the finished comparison";
    ASSERT_TRUE(app.sceneB.result());
    EXPECT_EQ(app.sceneB.result()->params.approxLevelSmooth, 6) << "B's scene is the current B, not the a = 4 one";
    EXPECT_EQ(app.scene.result()->params.approxLevelSmooth, 2);
    const int left = f.count(0, kGreen), right = f.count(1, kGreen);
    EXPECT_GT(left, 40) << "A's caps at a = 2";
    EXPECT_GT(left, 2 * right) << "B's caps at a = 6 are far smaller than A's at a = 2 (left " << left << ", right "
                               << right << ")";
}

// The balls slider: linked (the default) it sets both halves' count; unlinked each run keeps
// its own (the slider changed A only, B kept 24).
TEST(SideBySide, BallCountLinkedOrPerRun) {
    explorer::HeadlessContext gl(16, 16);
    explorer::ExplorerOptions o = cuboidRun();
    o.sideBySide = o.compare = true;
    o.compareWith = explorer::parseComparisonSpec("level=4");
    explorer::Explorer app(o);
    app.scene.applyLayerList("balls");
    app.initGl();
    app.runPipeline(true);
    app.syncWithModel();
    app.scene.find("balls")->setCount(1);  // the slider, linked
    const Frame linked = renderFrame(app);
    ASSERT_TRUE(app.splitView());
    EXPECT_EQ(app.sceneB.find("balls")->count(), 1) << "linked: B's count follows the slider";
    app.opt.linkRuns = false;  // "layer rows edit: B"
    app.panelEditsB = true;
    app.editedScene().find("balls")->setCount(200);
    const Frame own = renderFrame(app);
    EXPECT_EQ(app.scene.find("balls")->count(), 1) << "A keeps its count";
    EXPECT_EQ(app.sceneB.find("balls")->count(), 200) << "B has its own";
    const glm::vec3 violet(0.58f, 0.40f, 0.86f);
    auto ballPixels = [&](const Frame& f, int half) { return f.count(half, violet, 0.3f); };
    EXPECT_GT(ballPixels(own, 1), 2 * ballPixels(own, 0)) << "200 balls right, 1 left";
    EXPECT_GT(ballPixels(own, 1), ballPixels(linked, 1)) << "B's half gained balls";
}

// The comparison checkbox: a B spec chosen in the panel does not run B while the box is unticked
// (the "A | B" line and B's run went on); the lfs A - B colouring ticks it (it starts B by
// itself); unticked again, B's result leaves the scene and the legend says why.
TEST(SideBySide, ComparisonRunsOnlyWhileTicked) {
    explorer::HeadlessContext gl(16, 16);
    explorer::ExplorerOptions o = cuboidRun();
    o.compareWith = explorer::parseComparisonSpec("level=2");
    explorer::Explorer app(o);
    app.initGl();
    EXPECT_FALSE(app.comparisonWanted()) << "a spec alone is not the box";
    app.runPipeline(true);
    app.syncWithModel();
    EXPECT_FALSE(app.comparison.result()) << "B ran with its box unticked";
    app.scene.applyLayerList("lfs-diff");
    app.runPipeline(true);
    app.syncWithModel();
    EXPECT_TRUE(app.comparisonWanted()) << "lfs A - B ticks the comparison";
    ASSERT_TRUE(app.scene.comparison());
    EXPECT_EQ(surfaceLegend(app.scene), "lfs(A) - lfs(B)");
    app.opt.compare = false;  // unticked
    app.ensureComparison();
    app.syncWithModel();
    EXPECT_FALSE(app.scene.comparison());
    EXPECT_NE(surfaceLegend(app.scene).find("comparison run B is off"), std::string::npos) << surfaceLegend(app.scene);
}

// A B of other parameters is not A's comparison: after A reran at another level (B not yet),
// lfs(A) - lfs(B) must not pair the new A with the old B (the legend flipped between
// lfs(A) - lfs(B) and lfs(exact) - lfs(Bfr) for the same comparison).
TEST(SideBySide, AnOlderComparisonIsNotPairedWithTheNewRun) {
    explorer::HeadlessContext gl(16, 16);
    explorer::ExplorerOptions o = cuboidRun();
    o.compare = true;  // B: the other evaluator
    explorer::Explorer app(o);
    app.scene.applyLayerList("lfs-diff");
    app.initGl();
    app.runPipeline(true);
    app.syncWithModel();
    EXPECT_EQ(surfaceLegend(app.scene), "lfs(exact) - lfs(Bfr)");
    PipelineParams next = app.shown->params;
    next.level = 4;
    app.model.runSync(next);  // A alone, as when A finishes before B
    app.syncWithModel();
    EXPECT_FALSE(app.scene.comparison()) << "old B (l = 3) paired with the new A (l = 4)";
    EXPECT_EQ(surfaceLegend(app.scene).rfind("note: ", 0), 0u) << surfaceLegend(app.scene);
}

// In the window's loop: lfs A - B after changing the level and Run (it stayed at "display lfs
// not computed yet"), and the same difference in both halves (B's showed B - A).
TEST(SideBySide, LfsDifferenceAfterALevelChangeAndRunInBothHalves) {
    explorer::HeadlessContext gl(16, 16);
    explorer::ExplorerOptions o = cuboidRun();
    o.sideBySide = o.compare = true;
    o.compareWith = explorer::parseComparisonSpec("approx-level=2");
    explorer::Explorer app(o);
    app.scene.applyLayerList("lfs-diff");
    app.initGl();
    app.runPipeline(false);
    settle(app);
    EXPECT_EQ(surfaceLegend(app.scene), "lfs(A) - lfs(B)");
    app.opt.params.level = 4;
    app.runPipeline(false);
    for (int i = 0; i < 3; ++i) {  // frames while both run
        app.tick();
        app.syncWithModel();
        app.ensureComparison();
    }
    settle(app);
    ASSERT_TRUE(app.shown);
    EXPECT_EQ(app.shown->params.level, 4);
    EXPECT_EQ(surfaceLegend(app.scene), "lfs(A) - lfs(B)");
    const Frame f = renderFrame(app);
    ASSERT_TRUE(app.splitView());
    EXPECT_EQ(surfaceLegend(app.sceneB), "lfs(A) - lfs(B)") << "B's half shows the same difference";
    // The same values in the same colours: each half's red and blue shares alike (B's half was
    // lfs(B) - lfs(A), red and blue swapped).
    const int rl = f.signed_(0, true), bl = f.signed_(0, false), rr = f.signed_(1, true), br = f.signed_(1, false);
    std::printf("lfs A - B pixels: left red %d blue %d, right red %d blue %d\n", rl, bl, rr, br);
    EXPECT_GT(rl + bl, 150) << "the difference shows on A's half";
    EXPECT_LT(std::abs(rl - rr) + std::abs(bl - br), std::abs(rl - br) + std::abs(bl - rr))
        << "B's half has A's signs, not swapped ones";
}

// Picks are each run's own: a pick in A is, in B's scene, B's foot vertex nearest to A's foot
// point (another foot tessellation at another level), not A's vertex index.
TEST(SideBySide, EachRunPicksItsOwnFootPoint) {
    explorer::HeadlessContext gl(16, 16);
    explorer::ExplorerOptions o = cuboidRun();
    o.sideBySide = o.compare = true;
    o.compareWith = explorer::parseComparisonSpec("level=5");
    explorer::Explorer app(o);
    app.initGl();
    app.runPipeline(true);
    app.syncWithModel();
    renderFrame(app);
    ASSERT_TRUE(app.splitView());
    const auto& footA = *app.shown->foot;
    const auto& footB = *app.sceneB.result()->foot;
    ASSERT_NE(footA.vertices.size(), footB.vertices.size()) << "two foot tessellations";
    const int v = int(footA.vertices.size()) - 7;
    app.pickVertex(v);
    const int w = app.sceneB.pickedVertex();
    ASSERT_GE(w, 0);
    const double d = (footB.vertices[std::size_t(w)].geom.p - footA.vertices[std::size_t(v)].geom.p).norm();
    double nearest = 1e300;
    for (const auto& s : footB.vertices) nearest = std::min(nearest, (s.geom.p - footA.vertices[std::size_t(v)].geom.p).norm());
    EXPECT_DOUBLE_EQ(d, nearest) << "B's pick is its own foot point nearest to A's";
    EXPECT_EQ(app.scene.pickedVertex(), v) << "A keeps its own";
}
