// `medialoop rates`: per-patch OpenSubdiv tessellation rates from lfs (seed ch. 6.1), the mesh
// they give, and its check as an eps-sample.
#include "PipelineOptions.h"
#include "SizeGuard.h"
#include "medialoop/base/AtomicFile.h"
#include "medialoop/base/Errors.h"
#include "medialoop/base/Geometry.h"
#include "medialoop/base/Parameters.h"
#include "medialoop/io/ResultIO.h"
#include "medialoop/mesh/MeshIO.h"
#include "medialoop/sampling/EpsAnalysis.h"
#include "medialoop/sampling/TessellationRates.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace medialoop::cli {
namespace {

std::string ratesCsv(const TriMesh& ctrl, const TessellationRates& tr, const Tessellation& t) {
    std::vector<long> trianglesOf(tr.patches.size(), 0);
    for (int k : t.trianglePatch) ++trianglesOf[k];
    std::ostringstream csv;
    csv.precision(17);
    csv << "patch,v0,v1,v2,rate,edge0,edge1,edge2,lfs_min,lfs_mean,patch_radius,triangles\n";
    for (std::size_t k = 0; k < tr.patches.size(); ++k) {
        const PatchRateInfo& p = tr.patches[k];
        const Tri& f = ctrl.faces[k];
        csv << k << ',' << f[0] << ',' << f[1] << ',' << f[2] << ',' << p.rate << ',' << p.edges[0] << ','
            << p.edges[1] << ',' << p.edges[2] << ',' << p.lfsMin << ',' << p.lfsMean << ',' << p.patchRadius << ','
            << trianglesOf[k] << '\n';
    }
    return csv.str();
}

// What a renderer feeds Bfr::Tessellation: per face its corners, the three edge rates (edge j
// from corner j to j+1, Bfr's rates[j]) and the inner rate; per control edge its one rate.
nlohmann::json ratesJson(const TriMesh& ctrl, const TessellationRates& tr) {
    nlohmann::json faces = nlohmann::json::array(), edges = nlohmann::json::array();
    for (std::size_t k = 0; k < tr.patches.size(); ++k) {
        const PatchRateInfo& p = tr.patches[k];
        const Tri& f = ctrl.faces[k];
        faces.push_back({{"patch", k}, {"corners", {f[0], f[1], f[2]}}, {"inner_rate", p.rate},
                         {"edge_rates", {p.edges[0], p.edges[1], p.edges[2]}}});
    }
    for (const auto& [key, rate] : tr.rates.edge)
        edges.push_back({{"vertices", {long(key >> 32), long(key & 0xffffffffu)}}, {"rate", rate}});
    return {{"eps", tr.eps}, {"from", toString(tr.from)}, {"faces", faces}, {"edges", edges}};
}

}  // namespace

void registerRates(CLI::App& app, const GlobalOptions& g, Commands& cmds) {
    auto a = std::make_shared<PipelineArgs>();
    auto from = std::make_shared<std::string>("min");
    auto level = std::make_shared<int>(32);
    auto maxRate = std::make_shared<int>(256);
    auto* sub = app.add_subcommand("rates", "Per-patch Bfr tessellation rates from lfs, and the mesh they give");
    addPipelineOptions(sub, *a, true);
    sub->add_option("--from", *from,
                    "min: certified rates (every facet passes --criterion: tight, or the seed's lfs(c) > 3r/eps); "
                    "mean: one rate from the mean lfs over the patch (uncertified)")
        ->check(CLI::IsMember({"min", "mean"}))
        ->capture_default_str();
    addCriterionOption(sub, *a);
    sub->add_option("--analysis-level", *level, "Level of the independent eps-sample check of rates_mesh.obj (0: skip)")
        ->check(CLI::Range(0, kTessellationLevel.hi))
        ->capture_default_str();
    sub->add_option("--max-rate", *maxRate, "Largest per-patch rate")
        ->check(CLI::Range(1, kMaxTessellationRate))
        ->capture_default_str();
    cmds.add(sub, [=, &g] {
        checkOutDir(a->outDir);
        a->params.computeSampling = false;
        auto r = runWithProgress(*a, g);
        if (*level > 0)
            checkCountLimit("--analysis-level", std::to_string(*level),
                            0.5 * double(r->mesh->mesh.faces.size()) * std::pow(*level, 2), "analysis points", a->force);
        // The rates' certification costs about as much per facet as the eps-sampling's test of
        // one sub-triangle, so the same size estimate guards it.
        checkEpsSamplingSize(*r, a->params.eps, a->force);
        ProgressBar bar(!g.quiet);
        TessellationRateOptions o;
        o.eps = a->params.eps;
        o.from = *from == "mean" ? RateSource::MeanLfs : RateSource::MinLfs;
        o.criterion = r->params.criterion;
        o.tolExp = a->params.tolExp;
        o.maxRate = *maxRate;
        o.singularRadius = a->params.delta * r->surface->diameter();
        const auto t0 = std::chrono::steady_clock::now();
        const TessellationRates tr = computeTessellationRates(*r->surface, *r->lfs, o, bar.callback(), &interruptToken());
        // Facets no rate up to the cap certifies: the mesh would not be the eps-sample asked for.
        if (o.from == RateSource::MinLfs && tr.facetsFailingAtRateCap > 0)
            throw InputError(std::to_string(tr.facetsFailingAtRateCap) + " facets need a rate above --max-rate " +
                             std::to_string(o.maxRate) + " for eps = " + formatNumber(o.eps) + ": raise --max-rate");
        const Tessellation t = tessellateWithRates(*r->surface, tr.rates, bar.callback(), &interruptToken());
        const double ratesSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

        // The mesh's vertices as the sample set under test.
        EpsSampling q;
        q.eps = o.eps;
        q.singularRadius = tr.singularRadius;
        q.unproven = tr.facetsUnprovenWithinDelta;
        for (const auto& v : t.vertices) q.samples.push_back({v.patch, v.u, v.v, v.geom.p, 0, 0.0});
        q.triangles = t.triangles;
        nlohmann::json analysis = nullptr;
        std::string text;
        int minRate = tr.patches.empty() ? 0 : tr.patches[0].rate, maxUsed = minRate;
        for (const auto& p : tr.patches) minRate = std::min(minRate, p.rate), maxUsed = std::max(maxUsed, p.rate);
        text += "rates (" + std::string(toString(o.from)) + " lfs, eps = " + std::to_string(o.eps) + "): " +
                std::to_string(minRate) + " .. " + std::to_string(maxUsed) + "; " + std::to_string(t.triangles.size()) +
                " triangles, " + std::to_string(t.vertices.size()) + " vertices\n";
        if (*level > 0) {
            const EpsAnalysis an = analyzeEpsSampling(*r->surface, q, *r->lfs, *level, bar.callback(), &interruptToken());
            analysis = {{"analysis_level", *level},          {"analysis_points", an.points.size()},
                        {"ratio_max", an.maxRatio},           {"ratio_q50", an.q50},
                        {"ratio_q99", an.q99},                {"violations", an.violations},
                        {"points_excluded_within_delta", an.excludedWithinDelta}};
            text += "analysis at level " + std::to_string(*level) + ": d(p,Q)/lfs(p) max " + std::to_string(an.maxRatio) +
                    "; violations of eps = " + std::to_string(o.eps) + ": " + std::to_string(an.violations) + "\n";
        }
        bar.done();

        // Staged: the folder gets every file or, on an error or interrupt, none.
        StagedOutputFolder staged = stageOutDir(a->outDir);
        const TriMesh& ctrl = r->surface->controlMesh();
        writeTextFile(staged.path("rates.csv"), ratesCsv(ctrl, tr, t));
        writeTextFile(staged.path("rates.json"), ratesJson(ctrl, tr).dump(1) + "\n");
        std::vector<Vec3> normals = t.normals();
        ObjWriteOptions w;
        w.normals = &normals;
        w.header = "medialoop rates: Bfr tessellation at per-patch rates (" + std::string(toString(o.from)) +
                   " lfs, eps = " + std::to_string(o.eps) + ")";
        writeObj(staged.path("rates_mesh.obj"), t.mesh(), w);
        nlohmann::json j = {{"parameters", paramsJson(r->params)},
                            {"control_mesh", controlMeshJson(*r->mesh)},
                            {"rates",
                             {{"from", toString(o.from)},
                              {"criterion", toString(o.criterion)},
                              {"eps", o.eps},
                              {"min_rate", minRate},
                              {"max_rate", maxUsed},
                              {"rate_cap", o.maxRate},
                              {"certification_rounds", tr.rounds},
                              {"facets_certified", tr.facetsCertified},
                              {"facets_unproven_within_delta", tr.facetsUnprovenWithinDelta},
                              {"facets_failing_at_rate_cap", tr.facetsFailingAtRateCap},
                              {"delta", tr.singularRadius},
                              {"seconds", ratesSeconds}}},
                            {"mesh", {{"triangles", t.triangles.size()}, {"vertices", t.vertices.size()}}},
                            {"analysis", analysis},
                            {"from_cache", r->axisFromCache},
                            {"timings_s", timingsJson(*r)},
                            {"peak_memory_mib", peakMemoryMiB()}};
        j["lfs_error"] = lfsErrorJson(*r);
        writeSummary(staged.path("summary.json"), j);
        publishOutDir(staged);
        report(g, text + "wrote " + a->outDir + "/{rates.csv, rates.json, rates_mesh.obj, summary.json}\n", j);
    });
}

}  // namespace medialoop::cli
