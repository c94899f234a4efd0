// The explorer's lfs-difference map (app/explorer/LfsDifference.h) on two real pipeline runs,
// Bfr and exact: their display tessellations line up vertex by vertex (the property the map
// rests on), the difference has both signs near the EVs, swapping the runs negates it, and
// runs that do not pair up give no map and say why.
#include "LfsDifference.h"

#include "medialoop/mesh/MeshIO.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace fs = std::filesystem;
using namespace medialoop;

namespace {

// Eight equator vertices (valence 4) and two valence-8 apexes, jittered.
TriMesh bipyramid8() {
    const int n = 8;
    auto jitter = [](int i, int k) { return 0.1 * std::sin(12.9898 * i + 78.233 * k); };
    TriMesh m;
    for (int i = 0; i < n; ++i) {
        const double a = 2 * M_PI * i / n;
        m.points.emplace_back(std::cos(a) + jitter(i, 0), std::sin(a) + jitter(i, 1), jitter(i, 2));
    }
    m.points.emplace_back(jitter(n, 0), jitter(n, 1), 1.0 + jitter(n, 2));
    m.points.emplace_back(jitter(n + 1, 0), jitter(n + 1, 1), -1.0 + jitter(n + 1, 2));
    for (int i = 0; i < n; ++i) {
        const int j = (i + 1) % n;
        m.faces.push_back({i, j, n});
        m.faces.push_back({j, i, n + 1});
    }
    return m;
}

std::shared_ptr<const PipelineResult> run(LimitSurface::Evaluator evaluator, int displayLevel, int level = 3) {
    const fs::path mesh = fs::path(SCREENSHOT_OUT_DIR) / "lfs-difference-bipyramid8.obj";
    fs::create_directories(mesh.parent_path());
    writeObj(mesh.string(), bipyramid8());
    PipelineParams p;
    p.meshPath = mesh.string();
    p.level = level;
    p.startLevel = 6;
    p.approxLevelSmooth = 2;
    p.evaluator = evaluator;
    p.computeSampling = false;
    p.useCache = false;
    p.displayLevel = displayLevel;
    auto r = runPipeline(p, nullptr, {}, nullptr);
    EXPECT_TRUE(r->error.empty()) << r->error;
    return r;
}

}  // namespace

TEST(LfsDifference, BfrAndExactRunsLineUpAndDifferWithBothSigns) {
    const auto bfr = run(LimitSurface::Evaluator::Bfr, 6), exact = run(LimitSurface::Evaluator::Exact, 6);
    ASSERT_TRUE(bfr->display && exact->display);
    ASSERT_EQ(bfr->display->vertices.size(), exact->display->vertices.size());
    for (std::size_t i = 0; i < bfr->display->vertices.size(); ++i) {
        const SurfaceSample &a = bfr->display->vertices[i], &b = exact->display->vertices[i];
        ASSERT_TRUE(a.patch == b.patch && a.u == b.u && a.v == b.v) << "display vertex " << i;
    }
    const explorer::LfsDifference d = explorer::lfsDifference(*bfr, exact.get());
    ASSERT_EQ(d.perVertex.size(), bfr->display->vertices.size()) << d.why;
    EXPECT_GT(d.positive, 0);
    EXPECT_GT(d.negative, 0);
    EXPECT_GT(d.maxAbs, 1e-6f);
    const double D = bfr->mesh->stats.diameter;
    for (std::size_t i = 0; i < d.perVertex.size(); i += 97)
        EXPECT_NEAR(d.perVertex[i], ((*exact->displayLfs)[i] - (*bfr->displayLfs)[i]) / D, 1e-6);
    // Either run can be the shown one: the map is always exact minus Bfr.
    const explorer::LfsDifference swapped = explorer::lfsDifference(*exact, bfr.get());
    ASSERT_EQ(swapped.perVertex.size(), d.perVertex.size());
    for (std::size_t i = 0; i < d.perVertex.size(); ++i) ASSERT_EQ(swapped.perVertex[i], d.perVertex[i]);
    std::printf("[ lfs difference ] %zu display vertices: %d exact larger, %d smaller, max |diff| %.2e D\n",
                d.perVertex.size(), d.positive, d.negative, double(d.maxAbs));
}

TEST(LfsDifference, RunsThatDoNotPairGiveNoMap) {
    const auto bfr = run(LimitSurface::Evaluator::Bfr, 4), coarse = run(LimitSurface::Evaluator::Exact, 3);
    EXPECT_TRUE(explorer::lfsDifference(*bfr, nullptr).perVertex.empty());
    const explorer::LfsDifference same = explorer::lfsDifference(*bfr, bfr.get());
    EXPECT_TRUE(same.perVertex.empty());
    EXPECT_NE(same.why.find("same parameters"), std::string::npos) << same.why;
    const explorer::LfsDifference other = explorer::lfsDifference(*bfr, coarse.get());
    EXPECT_TRUE(other.perVertex.empty());
    EXPECT_NE(other.why.find("differ"), std::string::npos) << other.why;
}

// Run B with another foot-point level (ComparisonSpec.h): the map is lfs(A) - lfs(B) of the
// shown run A, vertex by vertex, it names the level as the difference, swapping the runs
// negates it, and the coarser foot points' error shows as a nonzero difference.
TEST(LfsDifference, RunsOfTwoLevelsGiveAMinusB) {
    const auto coarse = run(LimitSurface::Evaluator::Bfr, 5, 2), fine = run(LimitSurface::Evaluator::Bfr, 5, 5);
    const explorer::LfsDifference d = explorer::lfsDifference(*coarse, fine.get());
    ASSERT_EQ(d.perVertex.size(), coarse->display->vertices.size()) << d.why;
    EXPECT_EQ(d.minuend, "A");
    EXPECT_EQ(d.differ, "l = 2 | 5");
    const double D = coarse->mesh->stats.diameter;
    for (std::size_t i = 0; i < d.perVertex.size(); ++i)
        ASSERT_NEAR(d.perVertex[i], ((*coarse->displayLfs)[i] - (*fine->displayLfs)[i]) / D, 1e-6) << i;
    EXPECT_GT(d.maxAbs, 1e-5f) << "level 2's soups are coarser than level 5's";
    EXPECT_LT(d.maxAbs, 0.2f) << "both are the lfs of one surface";
    const explorer::LfsDifference swapped = explorer::lfsDifference(*fine, coarse.get());
    ASSERT_EQ(swapped.perVertex.size(), d.perVertex.size());
    for (std::size_t i = 0; i < d.perVertex.size(); ++i) ASSERT_EQ(swapped.perVertex[i], -d.perVertex[i]);
    EXPECT_EQ(swapped.differ, "l = 5 | 2");
}
