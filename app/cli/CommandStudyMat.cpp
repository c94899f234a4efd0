// medialoop study mat MESH --spheres 50,100,200,500,1000 --out DIR: the inner medial mesh
// (medial-mesh) simplified to each sphere count by Q-MAT's sphere quadric error, and how well
// each envelope reconstructs the limit surface (medial/MedialEnvelope.h): the curve of error
// over spheres as Q-MAT's papers plot it, with the topology kept at every count.
#include "MedialMeshReport.h"
#include "PipelineOptions.h"
#include "PlotScript.h"
#include "SizeGuard.h"
#include "StudyLists.h"
#include "medialoop/base/AtomicFile.h"
#include "medialoop/medial/MedialMeshPruning.h"
#include "medialoop/medial/MedialMeshSimplification.h"
#include "medialoop/surface/Tessellation.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sstream>

#ifndef MEDIALOOP_MAT_PLOT_SCRIPT
#define MEDIALOOP_MAT_PLOT_SCRIPT "scripts/plot_mat.py"
#endif

namespace medialoop::cli {
namespace {

constexpr IntRange kSphereCount{"sphere count", 1, kMedialMeshSpheres.hi};

void runStudyMat(PipelineArgs& a, const std::string& counts, int envelopeLevel, bool noPlots, const GlobalOptions& g) {
    using Clock = std::chrono::steady_clock;
    const std::vector<int> targets = parseIncreasingList(counts, "--spheres", kSphereCount);
    a.params.computeSampling = false;
    checkOutDir(a.outDir);
    const int sampleLevel = envelopeLevel > 0 ? envelopeLevel : std::clamp(2 * a.params.level, 8, 64);
    auto r = runWithProgress(a, g);
    checkCountLimit("--envelope-level", std::to_string(sampleLevel),
                    uniformTessellationVertices(double(r->mesh->mesh.points.size()), double(r->mesh->mesh.faces.size()), sampleLevel),
                    "samples", a.force);
    ProgressBar bar(!g.quiet);
    const MedialMesh full = buildPrunedMedialMesh(*r->foot, *r->spheres, MedialSide::Inner, a.params.medialMeshPrune, nullptr,
                                                  nullptr, bar.callback(), &interruptToken());
    std::string text = "study mat of " + a.params.meshPath + " at l=" + std::to_string(a.params.level) + "\n";
    nlohmann::json rows = nlohmann::json::array();
    std::ostringstream csv;
    csv.precision(9);
    csv << "target,vertices,edges,triangles,euler_characteristic,components,self_intersections,hausdorff_D,"
           "surface_to_envelope_D,mean_surface_to_envelope_D,envelope_outside_D,seconds\n";
    auto add = [&](int target, const MedialMesh& mesh, double seconds) {
        nlohmann::json row = measureMedialMesh(mesh, MedialSide::Inner, *r->surface, sampleLevel,
                                               target > 0 ? ("N=" + std::to_string(target)).c_str() : "full", text);
        row["target"] = target;
        row["seconds"] = seconds;
        const auto& t = row["topology"];
        const auto& e = row["envelope"];
        csv << target << ',' << t["vertices"].get<int>() << ',' << t["edges"].get<int>() << ',' << t["triangles"].get<int>() << ','
            << t["euler_characteristic"].get<int>() << ',' << t["components"].get<int>() << ','
            << row["self_intersections"].get<long>() << ',' << e["hausdorff_D"].get<double>() << ','
            << e["surface_to_envelope_D"].get<double>() << ',' << e["mean_surface_to_envelope_D"].get<double>() << ','
            << e["envelope_outside_D"].get<double>() << ',' << seconds << '\n';
        rows.push_back(row);
    };
    add(0, full, 0);
    for (int target : targets) {
        const auto t0 = Clock::now();
        MedialSimplificationOptions o;
        o.targetVertices = target;
        MedialSimplificationStatistics stats;
        const MedialMesh simple = simplifyMedialMesh(full, o, &stats, &interruptToken());
        add(target, simple, std::chrono::duration<double>(Clock::now() - t0).count());
        rows.back()["reached_target"] = stats.reachedTarget;
    }
    bar.done();
    StagedOutputFolder staged = stageOutDir(a.outDir);
    writeTextFile(staged.path("mat.csv"), csv.str());
    std::string why;
    const bool plotted = !noPlots && runPlotScript(MEDIALOOP_MAT_PLOT_SCRIPT, "MEDIALOOP_MAT_PLOT_SCRIPT", staged.staging(), why);
    if (!noPlots && !plotted && !g.quiet) std::fprintf(stderr, "medialoop: warning: plot skipped: %s\n", why.c_str());
    nlohmann::json j = {{"parameters", paramsJson(r->params)},
                        {"control_mesh", controlMeshJson(*r->mesh)},
                        {"foot_points", r->foot->vertices.size()},
                        {"envelope_sample_level", sampleLevel},
                        {"units", "errors in D (bounding-box diagonal); target 0 is the full medial mesh"},
                        {"rows", rows},
                        {"plots", plotted},
                        {"timings_s", timingsJson(*r)}};
    writeSummary(staged.path("summary.json"), j);
    publishOutDir(staged);
    report(g, text + "wrote " + a.outDir + "/{mat.csv, summary.json" + (plotted ? ", mat.png" : "") + "}\n", j);
}

}  // namespace

void registerStudyMat(CLI::App* study, const GlobalOptions& g, Commands& cmds) {
    auto a = std::make_shared<PipelineArgs>();
    auto counts = std::make_shared<std::string>("50,100,200,500,1000");
    auto envelopeLevel = std::make_shared<int>(0);
    auto noPlots = std::make_shared<bool>(false);
    auto* sub = study->add_subcommand(
        "mat", "The inner medial mesh simplified to each sphere count (Q-MAT's sphere quadric error, topology kept): "
               "the envelope's Hausdorff error to the limit surface per count (mat.csv, mat.png)");
    addPipelineOptions(sub, *a, false);
    sub->add_option("--spheres", *counts, "Strictly increasing sphere counts, comma-separated or A..B")->capture_default_str();
    sub->add_option("--envelope-level", *envelopeLevel,
                    "Tessellation level of the surface samples the error is measured on (0: 2 l, at least 8)")
        ->check(rangeOf(kTessellationLevel));
    sub->add_option("--prune", a->params.medialMeshPrune,
                    "Prune the full mesh to the lambda-medial axis, lambda = this many mean foot spacings (0: not)")
        ->check(CLI::Range(0.0, 100.0))
        ->capture_default_str();
    sub->add_flag("--no-plots", *noPlots, "Write the CSV and summary only");
    cmds.add(sub, [=, &g] { runStudyMat(*a, *counts, *envelopeLevel, *noPlots, g); });
}

}  // namespace medialoop::cli
