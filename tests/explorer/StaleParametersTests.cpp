// The panel's "parameters changed - Run" line (Explorer::parametersStale) on real runs: the
// view is of the panel's parameters right after a run, out of date after an edit (level, mesh
// field), in date again when the edit is undone; and the cache flag the panel reports.
#include "Contexts.h"
#include "Explorer.h"

#include "medialoop/mesh/MeshIO.h"
#include "medialoop/mesh/ShapeGenerators.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

using namespace medialoop;
namespace fs = std::filesystem;

namespace {

explorer::ExplorerOptions smallRun(const fs::path& cacheDir, bool useCache) {
    const fs::path dir = fs::path(SCREENSHOT_OUT_DIR);
    fs::create_directories(dir);
    const fs::path mesh = dir / "stale-cuboid.obj";
    writeObj(mesh.string(), makeCuboid(2, 1, 1));
    explorer::ExplorerOptions o;
    o.meshPath = mesh.string();
    o.params.level = 3;
    o.params.computeSampling = false;
    o.params.useCache = useCache;
    o.params.cacheDir = cacheDir.string();
    o.displayLevel = 4;
    return o;
}

}  // namespace

TEST(StaleParameters, AnEditMarksTheViewOutOfDateUntilUndoneOrRun) {
    explorer::HeadlessContext gl(64, 64);  // Scene::rebuild uploads to GL
    explorer::Explorer app(smallRun("", false));
    EXPECT_TRUE(app.parametersStale()) << "nothing run yet";
    app.runPipeline(true);
    app.syncWithModel();
    ASSERT_TRUE(app.shown && app.shown->error.empty());
    EXPECT_FALSE(app.parametersStale());
    app.opt.params.level = 5;
    EXPECT_TRUE(app.parametersStale()) << "level edited";
    app.opt.params.level = 3;
    EXPECT_FALSE(app.parametersStale()) << "edit undone";
    app.opt.threads = 1;
    EXPECT_FALSE(app.parametersStale()) << "threads change only the speed";
    std::snprintf(app.meshPathBuf, sizeof app.meshPathBuf, "%s", "other.obj");
    EXPECT_TRUE(app.parametersStale()) << "mesh field edited";
    std::snprintf(app.meshPathBuf, sizeof app.meshPathBuf, "%s", app.opt.meshPath.c_str());
    app.opt.params.eps = 0.25;
    app.runPipeline(true);
    app.syncWithModel();
    EXPECT_FALSE(app.parametersStale()) << "run with the edited parameters";
}

TEST(StaleParameters, ASecondSessionOnTheSameParametersReadsTheMedialAxisFromTheCache) {
    const fs::path cache = fs::path(SCREENSHOT_OUT_DIR) / "stale-cache";
    fs::remove_all(cache);
    explorer::HeadlessContext gl(64, 64);
    {
        explorer::Explorer first(smallRun(cache, true));
        first.runPipeline(true);
        first.syncWithModel();
        ASSERT_TRUE(first.shown && first.shown->error.empty());
        EXPECT_FALSE(first.shown->axisFromCache);
    }
    explorer::Explorer second(smallRun(cache, true));
    second.runPipeline(true);
    second.syncWithModel();
    ASSERT_TRUE(second.shown);
    EXPECT_TRUE(second.shown->axisFromCache) << "the panel's green 'medial axis from the cache' line";
    EXPECT_FALSE(second.parametersStale());
}

// The rate colouring (issue 12): a visible layer showing the rates makes the worker compute
// them; switched on after a run, the rerun reuses the medial axis and adds only the rates; the
// criterion is a parameter of the run (another criterion is another eps-sampling).
TEST(StaleParameters, TheRateColouringHasTheWorkerComputeTheRates) {
    explorer::HeadlessContext gl(64, 64);
    explorer::ExplorerOptions o = smallRun("", false);
    o.params.eps = 1;
    explorer::Explorer app(o);
    app.runPipeline(true);
    app.syncWithModel();
    ASSERT_TRUE(app.shown && app.shown->error.empty());
    EXPECT_FALSE(app.shown->rates) << "no layer shows the rates";
    const auto axis = app.shown->axis;
    app.scene.applyLayerList("rates");
    EXPECT_TRUE(app.scene.wantsRates());
    EXPECT_TRUE(app.parametersStale()) << "the shown run has no rates";
    app.runPipeline(true);
    app.syncWithModel();
    ASSERT_TRUE(app.shown && app.shown->error.empty());
    ASSERT_TRUE(app.shown->rates);
    EXPECT_EQ(app.shown->axis, axis) << "the medial axis is reused, only the rates are new";
    EXPECT_EQ(app.shown->rates->patches.size(), std::size_t(app.shown->surface->numPatches()));
    EXPECT_EQ(app.shown->rates->eps, 1.0);
    EXPECT_FALSE(app.parametersStale());
    // Rates no layer shows any more do not make the view out of date.
    app.scene.applyLayerList("ma-inner");
    EXPECT_FALSE(app.scene.wantsRates());
    EXPECT_FALSE(app.parametersStale());
    app.opt.params.criterion = EpsCriterion::Seed;
    EXPECT_FALSE(app.parametersStale()) << "no layer shows anything of eps or its criterion";
    app.scene.applyLayerList("eps");
    EXPECT_TRUE(app.parametersStale()) << "criterion edited, and the eps layer shows the sampling";
}

// The eps-sampling on demand: the worker runs it only while the eps layer is shown (the first
// look has none); switched on after a run, the rerun reuses every other stage; an eps edit
// with no eps layer leaves the view up to date, with it the view is stale.
TEST(StaleParameters, TheEpsLayerHasTheWorkerRunTheSampling) {
    explorer::HeadlessContext gl(64, 64);
    explorer::ExplorerOptions o = smallRun("", false);
    o.params.computeSampling = true;  // what the options say is overruled by the layers
    explorer::Explorer app(o);
    EXPECT_FALSE(app.scene.wantsSampling()) << "the first look shows no eps mesh";
    app.runPipeline(true);
    app.syncWithModel();
    ASSERT_TRUE(app.shown && app.shown->error.empty());
    EXPECT_FALSE(app.shown->eps);
    EXPECT_TRUE(app.shown->axis);
    app.opt.params.eps = 0.25;
    EXPECT_FALSE(app.parametersStale()) << "eps changes nothing shown";
    const auto axis = app.shown->axis;
    app.scene.applyLayerList("eps");
    EXPECT_TRUE(app.parametersStale());
    app.runPipeline(true);
    app.syncWithModel();
    ASSERT_TRUE(app.shown && app.shown->eps);
    EXPECT_EQ(app.shown->axis, axis) << "only the sampling is new";
    EXPECT_EQ(app.shown->params.eps, 0.25);
    EXPECT_FALSE(app.parametersStale());
    app.opt.params.eps = 0.5;
    EXPECT_TRUE(app.parametersStale()) << "eps edited while the eps layer shows";
}

// Issue 23: a value outside core's ranges (a typed eps of -11e9 reached the pipeline, which
// wiped the scene) is refused before the run: the last good result stays, the reason is in the
// status line as an error, and the view is marked out of date against the edited value.
TEST(StaleParameters, AnOutOfRangeValueIsRefusedAndTheLastGoodResultStays) {
    explorer::HeadlessContext gl(64, 64);
    explorer::Explorer app(smallRun("", false));
    app.runPipeline(true);
    app.syncWithModel();
    ASSERT_TRUE(app.shown && app.shown->error.empty());
    const auto good = app.shown;
    struct Edit { const char* what; double value; const char* message; };
    for (const Edit& edit : {Edit{"eps", -11e9, "eps must be in (0, 1], got -1.1e+10"},
                             Edit{"level", 0, "level l must be in [1, 128], got 0"},
                             Edit{"tol", 99, "m must be in [1, 15], got 99"}}) {
        SCOPED_TRACE(edit.what);
        const explorer::ExplorerOptions before = app.opt;
        if (std::string(edit.what) == "eps") app.opt.params.eps = edit.value;
        if (std::string(edit.what) == "level") app.opt.params.level = int(edit.value);
        if (std::string(edit.what) == "tol") app.opt.params.tolExp = int(edit.value);
        app.runPipeline(true);
        app.syncWithModel();
        EXPECT_EQ(app.shown, good) << "the last good result is still shown";
        EXPECT_TRUE(app.statusIsError);
        EXPECT_EQ(app.status.rfind("not run: ", 0), 0u) << app.status;
        EXPECT_NE(app.status.find(edit.message), std::string::npos) << app.status;
        // eps does not change a run without a sampling: only the others make the view stale.
        if (std::string(edit.what) != "eps") {
            EXPECT_TRUE(app.parametersStale());
        }
        app.opt = before;
    }
}
