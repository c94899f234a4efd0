// medialoop evaluate MESH --candidate RECON --out DIR: how far a reconstruction (or any
// triangle mesh) is from the limit surface, and its eps as a sampling (seed ch. 6.3).
#include "PipelineOptions.h"
#include "PlotScript.h"
#include "ReferenceOption.h"
#include "medialoop/base/AtomicFile.h"
#include "medialoop/base/Errors.h"
#include "medialoop/mesh/MeshIO.h"
#include "SizeGuard.h"
#include "medialoop/surface/Tessellation.h"
#include "medialoop/mesh/MeshValidation.h"
#include "medialoop/sampling/ReconstructionError.h"

#include <filesystem>
#include <sstream>

namespace medialoop::cli {
namespace {

nlohmann::json statsJson(const DistanceStats& s, double D) {
    return {{"samples", s.distances.size()},
            {"hausdorff_over_D", s.hausdorff / D},
            {"rms_over_D", s.rms / D},
            {"mean_over_D", s.mean / D}};
}

std::string distancesCsv(const ReconstructionError& e, double D) {
    std::ostringstream out;
    out.precision(10);
    out << "direction,distance_over_D\n";
    for (double d : e.candidateToSurface.distances) out << "candidate_to_surface," << d / D << "\n";
    for (double d : e.surfaceToCandidate.distances) out << "surface_to_candidate," << d / D << "\n";
    return out.str();
}

}  // namespace

void registerEvaluate(CLI::App& app, const GlobalOptions& g, Commands& cmds) {
    auto a = std::make_shared<PipelineArgs>();
    auto candidate = std::make_shared<std::string>();
    auto o = std::make_shared<ReconstructionErrorOptions>();
    auto noPlots = std::make_shared<bool>(false);
    auto refPoints = std::make_shared<long>(0);
    auto refEps = std::make_shared<double>(0.5);
    auto* sub = app.add_subcommand(
        "evaluate", "Distances between a candidate mesh (e.g. a reconstruction) and the limit surface, both ways, "
                    "and the candidate's vertices' eps as a sampling");
    addPipelineOptions(sub, *a, false);
    sub->add_option("--candidate", *candidate, "Candidate triangle mesh (.obj, .off, .ply, .stl)")->required();
    sub->add_option("--samples", o->candidateSamples, "Points sampled on the candidate, uniform by area")
        ->check(CLI::Range(std::size_t(1), std::size_t(20000000)))
        ->capture_default_str();
    sub->add_option("--surface-level", o->surfaceLevel,
                    "Tessellation level of the limit surface for the surface-to-candidate direction and the eps")
        ->check(rangeOf(kTessellationLevel))
        ->capture_default_str();
    sub->add_flag("--no-plots", *noPlots, "Write the CSV and summary only");
    addReferenceOption(sub, *refPoints);
    sub->add_option("--eps", *refEps, "eps of the candidate's vertices as a sampling, checked against the "
                                      "independent lfs (--reference-points)")
        ->check(epsRange())
        ->capture_default_str();
    cmds.add(sub, [=, &g] {
        a->params.computeSampling = false;
        checkOutDir(a->outDir);
        const TriMesh cand = readCandidateMesh(*candidate);  // before the pipeline: a bad file fails at once
        const TriMesh control = loadControlMesh(a->params.meshPath).mesh;
        checkCandidateNear(cand, control);
        checkCountLimit("--surface-level", std::to_string(o->surfaceLevel), uniformTessellationVertices(double(control.points.size()), double(control.faces.size()), o->surfaceLevel), "surface points", a->force);
        auto r = runWithProgress(*a, g);
        const double D = r->surface->diameter();
        ReconstructionErrorOptions opts = *o;
        opts.tauMesh = r->spheres->tauMesh;
        EpsSamplingOptions so = epsSamplingOptions(r->params, D);
        opts.singularRadius = singularRadius(so, D);  // the delta-disks sample and remesh leave out
        ProgressBar bar(!g.quiet);
        // A medial axis from the cache comes without the patch BVH the closest points need.
        std::shared_ptr<const PatchBvh> bvh = r->bvh;
        if (!bvh) bvh = std::make_shared<PatchBvh>(*r->surface, r->params.startLevel, bar.callback(), &interruptToken());
        const ReconstructionError e =
            measureReconstructionError(*bvh, r->lfs.get(), cand, opts, bar.callback(), &interruptToken());
        std::string refText;
        const nlohmann::json reference =
            referenceCheckJson(*r, *refPoints, cand.points, *refEps, opts.singularRadius, refText);
        bar.done();

        StagedOutputFolder staged = stageOutDir(a->outDir);
        writeTextFile(staged.path("distances.csv"), distancesCsv(e, D));
        std::string why;
        const bool plotted = !*noPlots && runPlotScript(MEDIALOOP_DISTANCE_PLOT_SCRIPT, "MEDIALOOP_DISTANCE_PLOT_SCRIPT", staged.staging(), why);
        if (!*noPlots && !plotted && !g.quiet) std::fprintf(stderr, "medialoop: warning: plot skipped: %s\n", why.c_str());
        nlohmann::json j = {{"parameters", paramsJson(r->params)},
                            {"candidate", *candidate},
                            {"candidate_vertices", cand.points.size()},
                            {"candidate_triangles", cand.faces.size()},
                            {"surface_level", opts.surfaceLevel},
                            {"sample_seed", opts.seed},
                            {"units", "distances in D (bounding-box diagonal of the control mesh)"},
                            {"diameter", D},
                            {"candidate_to_surface", statsJson(e.candidateToSurface, D)},
                            {"surface_to_candidate", statsJson(e.surfaceToCandidate, D)},
                            {"vertex_eps", e.vertexEps},
                            {"vertex_eps_at", {e.vertexEpsAt[0], e.vertexEpsAt[1], e.vertexEpsAt[2]}},
                            {"vertex_eps_outside", "the delta-disks around singular EVs (radius delta), as sample and remesh guarantee"},
                            {"delta", opts.singularRadius / D},
                            {"vertex_eps_within_delta", e.vertexEpsWithinDelta},
                            {"surface_points_within_delta", e.pointsWithinDelta},
                            {"histogram_png", plotted},
                            {"independent_lfs", reference},
                            {"timings_s", timingsJson(*r)},
                            {"peak_memory_mib", peakMemoryMiB()}};
        writeSummary(staged.path("summary.json"), j);
        publishOutDir(staged);
        std::ostringstream text;
        text.precision(4);
        text << "candidate " << *candidate << " vs the limit surface of " << a->params.meshPath << " (units of D):\n"
             << "  candidate -> surface: hausdorff " << e.candidateToSurface.hausdorff / D << ", rms "
             << e.candidateToSurface.rms / D << ", mean " << e.candidateToSurface.mean / D << "\n"
             << "  surface -> candidate: hausdorff " << e.surfaceToCandidate.hausdorff / D << ", rms "
             << e.surfaceToCandidate.rms / D << ", mean " << e.surfaceToCandidate.mean / D << "\n"
             << "  vertices as a sampling: eps = " << e.vertexEps << " outside the delta-disks (delta = "
             << opts.singularRadius / D << " D); " << e.vertexEpsWithinDelta << " within them (" << e.pointsWithinDelta
             << " surface points)\n"
             << refText
             << "wrote " << a->outDir << "/{summary.json, distances.csv" << (plotted ? ", distances.png" : "") << "}\n";
        report(g, text.str(), j);
    });
}

}  // namespace medialoop::cli
