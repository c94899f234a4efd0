// medialoop study convergence MESH --levels 2,4,8,12,16 --out DIR: the seed's convergence
// analysis over the foot-point level (ch. 5.1): the lfs RMSE at the level-4 vertices against
// the finest level (Fig. 5.4) and the distance of the medial points at the lifted control
// vertices from their finest-level position (ch. 5.1.1), per level, with the time per level.
#include "PipelineOptions.h"
#include "PlotScript.h"
#include "SizeGuard.h"
#include "StudyLists.h"
#include "medialoop/base/AtomicFile.h"
#include "medialoop/base/Errors.h"
#include "medialoop/medial/ConvergenceStudy.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#ifndef MEDIALOOP_CONVERGENCE_PLOT_SCRIPT
#define MEDIALOOP_CONVERGENCE_PLOT_SCRIPT "scripts/plot_convergence.py"
#endif

namespace medialoop::cli {
namespace {

struct ConvergenceArgs {
    PipelineArgs pipeline;  // mesh, out, l', m, evaluator, method, cache
    std::string levels = "2,4,8,12,16";
    int probeLevel = 4;  // the seed's lfs probes: the vertices of the level-4 tessellation
    bool noPlots = false;
};

struct LevelRun {
    int level = 0;
    std::size_t footPoints = 0;
    double seconds = 0;
    bool fromCache = false;
    ControlVertexSpheres control;
    std::vector<double> lfs;  // at the probes
};

double sideRms(const std::vector<MedialPointDeviation>& d, int side) {
    double s = 0;
    std::size_t n = 0;
    for (const auto& x : d)
        if (x.side == side) s += x.deviation * x.deviation, ++n;
    return n ? std::sqrt(s / double(n)) : 0.0;
}

void runConvergence(ConvergenceArgs& a, const GlobalOptions& g) {
    using Clock = std::chrono::steady_clock;
    const std::vector<int> levels = parseIncreasingList(a.levels, "--levels", kFootLevel, 2);
    checkOutDir(a.pipeline.outDir);
    checkFootLevelSize(a.pipeline.params.meshPath, "--levels", levels.back(), a.pipeline.force);  // before level 1 runs

    std::vector<LevelRun> runs;
    std::shared_ptr<const PipelineResult> previous;
    std::vector<Vec3> probes;
    double D = 0, tau = 0;
    int controlVertices = 0;
    for (int level : levels) {
        PipelineArgs p = a.pipeline;
        p.params.level = level;
        p.params.computeSampling = false;
        const auto t0 = Clock::now();
        auto r = runWithProgress(p, g, previous);
        LevelRun run;
        run.level = level;
        run.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
        run.fromCache = r->axisFromCache;
        run.footPoints = r->foot->vertices.size();
        if (probes.empty()) {
            D = r->surface->diameter();
            tau = r->spheres->tauMesh;
            controlVertices = int(r->surface->controlMesh().points.size());
            for (const auto& v : tessellate(*r->surface, a.probeLevel, {}, &interruptToken()).vertices)
                probes.push_back(v.geom.p);
        }
        run.control = controlVertexSpheres(*r->foot, *r->spheres, controlVertices);
        run.lfs = r->lfs->lfs(probes);
        runs.push_back(std::move(run));
        previous = r;
        checkInterrupted();
    }
    const LevelRun& finest = runs.back();
    const nlohmann::json params = paramsJson(previous->params);

    std::ostringstream csv, vcsv;
    csv.precision(9);
    vcsv.precision(9);
    csv << "level,foot_points,lfs_rmse,lfs_max_error,medial_rms_inner,medial_rms_outer,medial_rms,medial_max,"
           "medial_pairs,singular_pairs,medial_rms_nonsingular,seconds,from_cache\n";
    vcsv << "level,vertex,side,status,deviation,radius_gradient\n";
    nlohmann::json rows = nlohmann::json::array();
    std::ostringstream text;
    text.precision(3);
    text << "convergence toward l=" << finest.level << " (" << toString(previous->params.method) << ", in D; lfs at "
         << probes.size() << " level-" << a.probeLevel << " vertices, medial points at " << controlVertices
         << " control vertices):\n";
    for (const LevelRun& run : runs) {
        double sum = 0, worst = 0;
        for (std::size_t i = 0; i < probes.size(); ++i) {
            const double e = std::abs(run.lfs[i] - finest.lfs[i]) / D;
            sum += e * e;
            worst = std::max(worst, e);
        }
        const double lfsRmse = probes.empty() ? 0.0 : std::sqrt(sum / double(probes.size()));
        const std::vector<MedialPointDeviation> dev = medialPointDeviations(run.control, finest.control);
        double devMax = 0, sReg = 0;
        std::size_t nSingular = 0;
        for (const auto& d : dev) {
            devMax = std::max(devMax, d.deviation);
            // At a singular EV the certified radius is what tau allows, not a limit value.
            if (d.status == SphereStatus::Singular) ++nSingular;
            else sReg += d.deviation * d.deviation;
            if (run.level != finest.level)
                vcsv << run.level << ',' << d.vertex << ',' << (d.side < 0 ? "inner" : "outer") << ','
                     << toString(d.status) << ',' << d.deviation / D << ',' << d.radiusGradient << '\n';
        }
        const double rIn = sideRms(dev, -1) / D, rOut = sideRms(dev, 1) / D, rAll = rmsDeviation(dev) / D;
        const std::size_t nReg = dev.size() - nSingular;
        const double rReg = nReg ? std::sqrt(sReg / double(nReg)) / D : 0.0;
        csv << run.level << ',' << run.footPoints << ',' << lfsRmse << ',' << worst << ',' << rIn << ',' << rOut << ','
            << rAll << ',' << devMax / D << ',' << dev.size() << ',' << nSingular << ',' << rReg << ',' << run.seconds
            << ',' << (run.fromCache ? 1 : 0) << '\n';
        rows.push_back({{"level", run.level},
                        {"foot_points", run.footPoints},
                        {"lfs_rmse_over_D", lfsRmse},
                        {"lfs_max_error_over_D", worst},
                        {"medial_rms_inner_over_D", rIn},
                        {"medial_rms_outer_over_D", rOut},
                        {"medial_rms_over_D", rAll},
                        {"medial_max_over_D", devMax / D},
                        {"medial_pairs", dev.size()},
                        {"singular_pairs", nSingular},
                        {"medial_rms_nonsingular_over_D", rReg},
                        {"seconds", run.seconds},
                        {"axis_from_cache", run.fromCache}});
        text << "  l=" << run.level << ": lfs RMSE " << lfsRmse << ", medial points RMS " << rAll << " (away from "
             << "singular EVs " << rReg << ", max " << devMax / D << ")  " << run.seconds << " s"
             << (run.fromCache ? " (cache)" : "") << "\n";
    }

    StagedOutputFolder staged = stageOutDir(a.pipeline.outDir);
    writeTextFile(staged.path("convergence.csv"), csv.str());
    writeTextFile(staged.path("convergence_vertices.csv"), vcsv.str());
    std::string why;
    const bool plotted = !a.noPlots && runPlotScript(MEDIALOOP_CONVERGENCE_PLOT_SCRIPT,
                                                     "MEDIALOOP_CONVERGENCE_PLOT_SCRIPT", staged.staging(), why);
    if (!a.noPlots && !plotted && !g.quiet) std::fprintf(stderr, "medialoop: warning: plot skipped: %s\n", why.c_str());
    nlohmann::json j = {{"parameters", params},
                        {"levels", levels},
                        {"finest_level", finest.level},
                        {"probe_level", a.probeLevel},
                        {"probes", probes.size()},
                        {"control_vertices", controlVertices},
                        {"tau_mesh_over_D", tau / D},
                        {"units", "lfs and medial-point errors in D (bounding-box diagonal); seconds wall time per "
                                  "level (the first level also builds the surface and the start-value grid)"},
                        {"rows", rows},
                        {"plots", plotted}};
    writeSummary(staged.path("summary.json"), j);
    publishOutDir(staged);
    text << "wrote " << a.pipeline.outDir << "/{convergence.csv, convergence_vertices.csv, summary.json"
         << (plotted ? ", convergence.png" : "") << "}\n";
    report(g, text.str(), j);
}

}  // namespace

void registerStudyConvergence(CLI::App* study, const GlobalOptions& g, Commands& cmds) {
    auto a = std::make_shared<ConvergenceArgs>();
    auto* sub = study->add_subcommand(
        "convergence", "lfs RMSE against the finest level (seed Fig. 5.4) and the medial points at the lifted control "
                       "vertices against the finest level (ch. 5.1.1), per foot-point level, with time per level");
    addPipelineOptions(sub, a->pipeline, false);
    sub->remove_option(sub->get_option("--level"));
    sub->add_option("--levels", a->levels, "Strictly increasing foot-point levels, comma-separated or A..B; the last "
                                           "is the reference")
        ->capture_default_str();
    sub->add_option("--probe-level", a->probeLevel, "lfs is compared at the vertices of this tessellation level")
        ->check(rangeOf(kTessellationLevel))
        ->capture_default_str();
    sub->add_flag("--no-plots", a->noPlots, "Write the CSVs and summary only");
    cmds.add(sub, [a, &g] { runConvergence(*a, g); });
}

}  // namespace medialoop::cli
