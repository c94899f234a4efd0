#include "PipelineOptions.h"
#include "ReferenceOption.h"
#include "SizeGuard.h"
#include "medialoop/sampling/EpsSizeEstimate.h"
#include "medialoop/sampling/EpsAnalysis.h"
#include "medialoop/sampling/TriangleBudget.h"
#include "medialoop/base/Errors.h"
#include "medialoop/mesh/MeshIO.h"
#include "medialoop/io/ResultIO.h"

#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>

namespace medialoop::cli {
namespace {
namespace fs = std::filesystem;


nlohmann::json epsJson(const EpsSampling& e) {
    return {{"eps", e.eps},
            {"criterion", toString(e.criterion)},
            {"samples", e.samples.size()},
            {"triangles", e.triangles.size()},
            {"max_depth", e.maxDepth},
            {"sub_triangles_tested", e.subTriangles},
            {"sub_triangles_discarded_thin", e.discarded},
            {"sub_triangles_at_depth_cap", e.depthCapped},
            // The guarantee: an eps-sample outside balls of radius delta around the singular EVs.
            {"singular_vertices", e.singularVertices},
            {"delta", e.singularRadius},
            {"sub_triangles_unproven_within_delta", e.unproven}};
}

}  // namespace

void registerSample(CLI::App& app, const GlobalOptions& g, Commands& cmds) {
    auto a = std::make_shared<PipelineArgs>();
    auto triangles = std::make_shared<long>(0);
    auto* sub = app.add_subcommand("sample", "eps-sample the limit surface and triangulate the samples");
    addPipelineOptions(sub, *a, true);
    addCriterionOption(sub, *a);
    sub->add_option("--triangles", *triangles, "Instead of --eps: the eps whose mesh has at most N triangles, closest to N")
        ->check(medialoop::cli::positiveNumber())
        ->excludes(sub->get_option("--eps"));
    cmds.add(sub, [=, &g] {
        nlohmann::json trace = nlohmann::json::array();
        // The budget's samplings and the uniform comparison mesh have about N triangles.
        if (*triangles > 0) checkCountLimit("--triangles", std::to_string(*triangles), double(*triangles), "triangles", a->force);
        checkOutDir(a->outDir);
        // The medial axis and lfs first; the eps-sampling only once its size is known.
        a->params.computeSampling = false;
        auto r = runWithProgress(*a, g);
        double estimate = 0;
        if (*triangles == 0) {
            estimate = checkEpsSamplingSize(*r, a->params.eps, a->force);
            a->params.epsSubTriangleLimit = epsSubTriangleBudget(estimate);  // --force: none (runWithProgress)
            a->params.computeSampling = true;
            r = runWithProgress(*a, g, r);
        }
        std::optional<TriangleBudgetFit> fit;
        PipelineParams params = r->params;
        if (*triangles > 0) {
            ProgressBar bar(!g.quiet);
            EpsSamplingOptions o;
            o.tolExp = params.tolExp;
            o.criterion = params.criterion;
            o.singularRadius = params.delta * r->surface->diameter();
            try {
                fit = fitTriangleBudget(*r->surface, *r->lfs, *triangles, o, bar.callback(), &interruptToken());
            } catch (const InputError& e) {
                throw InputError(std::string("--triangles: ") + e.what());
            }
            params.eps = fit->sampling.eps;
            for (const auto& [eps, n] : fit->probes) trace.push_back({{"eps", eps}, {"triangles", n}});
        }
        StagedOutputFolder staged = stageOutDir(a->outDir);
        auto out = [&](const char* name) { return staged.path(name); };
        const EpsSampling& e = fit ? fit->sampling : *r->eps;
        writeEpsMesh(out("eps_mesh.obj"), e);
        writeEpsDepthCsv(out("eps_depth.csv"), e);
        writeEpsPoints(out("eps_points.csv"), e);
        nlohmann::json sampling = epsJson(e);
        if (estimate > 0) sampling["estimated_triangles"] = estimate;
        nlohmann::json j = {{"parameters", paramsJson(params)}, {"control_mesh", controlMeshJson(*r->mesh)}, {"sampling", sampling},
                            {"from_cache", r->axisFromCache},     {"timings_s", timingsJson(*r)},
                            {"peak_memory_mib", peakMemoryMiB()}};
        std::string text = "eps = " + std::to_string(e.eps) + ": " + std::to_string(e.samples.size()) + " samples, " +
                           std::to_string(e.triangles.size()) + " triangles, max depth " + std::to_string(e.maxDepth) +
                           "\n";
        if (*triangles > 0) {
            // For comparison, the uniform tessellation nearest in triangle count (F l^2 triangles).
            const int level = uniformLevelForTriangles(int(r->mesh->mesh.faces.size()), *triangles);
            Tessellation t = tessellate(*r->surface, level, {}, &interruptToken());
            std::vector<Vec3> normals = t.normals();
            ObjWriteOptions w;
            w.normals = &normals;
            writeObj(out("uniform_mesh.obj"), t.mesh(), w);
            j["triangle_budget"] = {{"target", *triangles}, {"bisection", trace},
                                    {"uniform_level", level}, {"uniform_triangles", t.triangles.size()}};
            text += "uniform tessellation for comparison: level " + std::to_string(level) + ", " +
                    std::to_string(t.triangles.size()) + " triangles (uniform_mesh.obj)\n";
        }
        j["lfs_error"] = lfsErrorJson(*r);
        writeSummary(out("summary.json"), j);
        publishOutDir(staged);
        report(g, text + "wrote " + a->outDir + "/{eps_mesh.obj, eps_points.csv, eps_depth.csv, summary.json}\n", j);
    });
}

void registerAnalyze(CLI::App& app, const GlobalOptions& g, Commands& cmds) {
    auto a = std::make_shared<PipelineArgs>();
    auto level = std::make_shared<int>(32);
    auto refLevel = std::make_shared<int>(16);
    auto uniform = std::make_shared<int>(0);
    auto refPoints = std::make_shared<long>(kReferencePointsDefault);
    auto* sub = app.add_subcommand("analyze", "Check an eps-sampling on a finer tessellation; lfs convergence of the MA");
    addPipelineOptions(sub, *a, true);
    addCriterionOption(sub, *a);
    sub->add_option("--analysis-level", *level, "Level of the independent check tessellation")
        ->check(rangeOf(kTessellationLevel))
        ->capture_default_str();
    sub->add_option("--reference-level", *refLevel, "Foot-point level of the reference MA for the lfs RMSE (0: skip)")
        ->check(CLI::Range(0, kFootLevel.hi))
        ->capture_default_str();
    sub->add_option("--uniform-level", *uniform,
                    "Check the vertices of the uniform tessellation at this level instead of the eps-sampling")
        ->check(medialoop::cli::nonNegativeNumber());
    addReferenceOption(sub, *refPoints);
    cmds.add(sub, [=, &g] {
        checkOutDir(a->outDir);
        a->params.computeSampling = false;
        auto r = runWithProgress(*a, g);
        // The check tessellation's vertices are the points checked (about F L^2 / 2), and a
        // uniform sample set has F U^2 triangles.
        const double faces = double(r->mesh->mesh.faces.size());
        checkCountLimit("--analysis-level", std::to_string(*level), 0.5 * faces * std::pow(*level, 2), "analysis points", a->force);
        if (*uniform > 0) checkCountLimit("--uniform-level", std::to_string(*uniform), faces * std::pow(*uniform, 2), "triangles", a->force);
        if (*uniform == 0) {
            a->params.epsSubTriangleLimit = epsSubTriangleBudget(checkEpsSamplingSize(*r, a->params.eps, a->force));
            a->params.computeSampling = true;
            r = runWithProgress(*a, g, r);
        }
        ProgressBar bar(!g.quiet);
        // The sample set under test: the eps-sampling, or a uniform tessellation's vertices.
        std::shared_ptr<const EpsSampling> q = r->eps;
        if (*uniform > 0) {
            auto u = std::make_shared<EpsSampling>();
            u->eps = a->params.eps;
            EpsSamplingOptions o;
            o.tolExp = a->params.tolExp;
            o.singularRadius = a->params.delta * r->surface->diameter();
            u->singularRadius = singularRadius(o, r->surface->diameter());
            const Tessellation t = tessellate(*r->surface, *uniform);
            for (const auto& v : t.vertices) u->samples.push_back({v.patch, v.u, v.v, v.geom.p, 0, 0.0});
            u->triangles = t.triangles;
            q = u;
        }
        const EpsAnalysis an = analyzeEpsSampling(*r->surface, *q, *r->lfs, *level, bar.callback(), &interruptToken());
        nlohmann::json j = {{"parameters", paramsJson(r->params)}, {"control_mesh", controlMeshJson(*r->mesh)},
                            {"analysis_level", *level},
                            {"analysis_points", an.points.size()},
                            {"ratio_max", an.maxRatio},
                            {"ratio_q50", an.q50},
                            {"ratio_q90", an.q90},
                            {"ratio_q99", an.q99},
                            {"violations", an.violations},
                            {"delta", q->singularRadius},
                            {"points_excluded_within_delta", an.excludedWithinDelta},
                            {"sub_triangles_unproven_within_delta", q->unproven},
                            {"violation_fraction", an.violationFraction},
                            {"samples", q->samples.size()},
                            {"triangles", q->triangles.size()},
                            {"sample_set", *uniform > 0 ? "uniform level " + std::to_string(*uniform) : "eps-sampling"}};
        std::string text = "analysis at level " + std::to_string(*level) + " (" + std::to_string(an.points.size()) +
                           " points): d(p,Q)/lfs(p) max " + std::to_string(an.maxRatio) + ", q50 " +
                           std::to_string(an.q50) + ", q99 " + std::to_string(an.q99) + "; violations of eps = " +
                           std::to_string(a->params.eps) + ": " + std::to_string(an.violations) + "\n";
        {
            std::vector<Vec3> samples;
            for (const auto& smp : q->samples) samples.push_back(smp.p);
            j["independent_lfs"] = referenceCheckJson(*r, *refPoints, samples, a->params.eps, q->singularRadius, text);
        }
        if (*refLevel > 0 && *refLevel != a->params.level) {
            PipelineParams p = r->params;
            p.level = *refLevel;
            p.computeSampling = false;
            auto ref = runPipeline(p, r, bar.callback(), &interruptToken());
            if (ref->cancelled) throw Interrupted();
            if (!ref->error.empty()) throw InputError(ref->error);
            const Tessellation probe = tessellate(*r->surface, 4);
            std::vector<Vec3> q;
            for (const auto& v : probe.vertices) q.push_back(v.geom.p);
            const double rmse = lfsRmse(*r->lfs, *ref->lfs, q, r->surface->diameter());
            j["lfs_rmse_vs_reference"] = {{"reference_level", *refLevel}, {"rmse_over_D", rmse}, {"probes", q.size()}};
            text += "lfs RMSE at the level-4 vertices, l=" + std::to_string(a->params.level) + " vs l=" +
                    std::to_string(*refLevel) + ": " + std::to_string(rmse) + " D\n";
        }
        bar.done();
        StagedOutputFolder staged = stageOutDir(a->outDir);
        auto out = [&](const char* name) { return staged.path(name); };
        std::ostringstream csv;
        csv.precision(17);
        csv << "x,y,z,d,lfs,ratio\n";
        for (std::size_t i = 0; i < an.points.size(); ++i)
            csv << an.points[i].x() << ',' << an.points[i].y() << ',' << an.points[i].z() << ',' << an.distance[i]
                << ',' << an.lfs[i] << ',' << an.ratio[i] << '\n';
        writeTextFile(out("analysis.csv"), csv.str());
        j["lfs_error"] = lfsErrorJson(*r);
        writeSummary(out("summary.json"), j);
        publishOutDir(staged);
        report(g, text + "wrote " + a->outDir + "/{analysis.csv, summary.json}\n", j);
    });
}

}  // namespace medialoop::cli
