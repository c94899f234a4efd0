// `medialoop remesh`: lfs-aware restricted-Delaunay remeshing of the limit surface (seed
// ch. 6.2), its shape and topology checks, and its check as an eps-sample.
#include "PipelineOptions.h"
#include "SizeGuard.h"
#include "medialoop/base/AtomicFile.h"
#include "medialoop/base/Errors.h"
#include "medialoop/io/ResultIO.h"
#include "medialoop/mesh/MeshIO.h"
#include "medialoop/sampling/EpsAnalysis.h"
#include "medialoop/sampling/EpsSizeEstimate.h"
#include "medialoop/sampling/LfsRemesh.h"
#include "medialoop/sampling/TriangleBudget.h"

#include <chrono>
#include <cmath>
#include <optional>

namespace medialoop::cli {
namespace {

nlohmann::json analysisJson(const EpsAnalysis& an, int level) {
    return {{"analysis_level", level},     {"analysis_points", an.points.size()}, {"ratio_max", an.maxRatio},
            {"ratio_q50", an.q50},         {"ratio_q99", an.q99},                 {"violations", an.violations},
            {"points_excluded_within_delta", an.excludedWithinDelta}};
}

// One-sided Hausdorff distance from the mesh's triangles to the limit surface, sampled at the
// triangles' vertices, edge midpoints and centroids (the vertices lie on the surface).
double hausdorffToSurface(const PatchBvh& bvh, const TriMesh& m, double D) {
    ClosestPointOptions cp;
    cp.multiStart = 4;
    double worst = 0;
    for (const Tri& t : m.faces) {
        const Vec3 a = m.points[t[0]], b = m.points[t[1]], c = m.points[t[2]];
        for (const Vec3& p : {Vec3((a + b) / 2), Vec3((b + c) / 2), Vec3((c + a) / 2), Vec3((a + b + c) / 3)}) {
            const SurfaceHit h = bvh.nearest(p, 0.1 * D, cp);
            if (h.patch >= 0) worst = std::max(worst, h.distance);
        }
    }
    return worst;
}

}  // namespace

void registerRemesh(CLI::App& app, const GlobalOptions& g, Commands& cmds) {
    auto a = std::make_shared<PipelineArgs>();
    auto triangles = std::make_shared<long>(0);
    auto level = std::make_shared<int>(32);
    auto domainLevel = std::make_shared<int>(0);
    auto angle = std::make_shared<double>(25);
    auto scale = std::make_shared<double>(0);
    auto rounds = std::make_shared<int>(5);
    auto noCertify = std::make_shared<bool>(false);
    auto* sub = app.add_subcommand("remesh", "lfs-aware restricted-Delaunay remeshing of the limit surface (CGAL Mesh_3)");
    addPipelineOptions(sub, *a, true);
    sub->add_option("--triangles", *triangles, "Instead of --eps: the size scale whose mesh has about N triangles")
        ->check(medialoop::cli::positiveNumber())
        ->excludes(sub->get_option("--eps"));
    sub->add_option("--analysis-level", *level, "Level of the independent eps-sample check (0: skip)")
        ->check(CLI::Range(0, kTessellationLevel.hi))
        ->capture_default_str();
    sub->add_option("--domain-level", *domainLevel, "Uniform tessellation level of the polyhedral domain (0: the finest up to 16 with about 120,000 "
                    "triangles at most)")
        ->check(CLI::Range(0, 32))
        ->capture_default_str();
    sub->add_option("--facet-angle", *angle, "Lower bound of the facets' angles in degrees, (0, 30]")
        ->check(finiteRange(1.0, 30.0))
        ->capture_default_str();
    sub->add_option("--size-scale", *scale, "Facet size = SCALE lfs (0: 0.8 eps, or 0.9 eps / (1 + eps) with --no-certify)")
        ->check(finiteRange(0.0, 10.0))
        ->excludes(sub->get_option("--triangles"));
    sub->add_option("--rounds", *rounds, "Meshing rounds: each refines where the eps certificate failed")
        ->check(CLI::Range(1, 20))
        ->capture_default_str();
    sub->add_flag("--no-certify", *noCertify, "One meshing round with the a-priori size, no eps certificate")
        ->excludes(sub->get_option("--triangles"));
    cmds.add(sub, [=, &g] {
        if (*triangles > 0) checkCountLimit("--triangles", std::to_string(*triangles), double(*triangles), "triangles", a->force);
        checkOutDir(a->outDir);
        a->params.computeSampling = false;
        auto r = runWithProgress(*a, g);
        const double faces = double(r->mesh->mesh.faces.size());
        if (*level > 0)
            checkCountLimit("--analysis-level", std::to_string(*level), 0.5 * faces * std::pow(*level, 2), "analysis points", a->force);
        if (*domainLevel > 0)
            checkCountLimit("--domain-level", std::to_string(*domainLevel), faces * std::pow(*domainLevel, 2),
                            "domain triangles", a->force);
        RemeshOptions o;
        o.eps = a->params.eps;
        o.sizeScale = *scale;
        o.facetAngle = *angle;
        o.domainLevel = *domainLevel;
        o.tolExp = a->params.tolExp;
        o.certify = !*noCertify;
        o.maxRounds = *rounds;
        o.singularRadius = a->params.delta * r->surface->diameter();
        // The remesh has about the tight eps-sampling's size: the same refusal and, against
        // lfs near 0 between the estimate's points, the same budget (EpsSizeEstimate.h).
        if (*triangles > 0) o.maxTriangles = epsSubTriangleBudget(double(*triangles));
        else o.maxTriangles = epsSubTriangleBudget(checkEpsSamplingSize(*r, a->params.eps, a->force));
        if (a->force) o.maxTriangles = 0;
        ProgressBar bar(!g.quiet);
        // The closest-point structure: the pipeline's, or built here when the medial axis came from the cache.
        std::shared_ptr<const PatchBvh> bvh = r->bvh;
        if (!bvh) bvh = std::make_shared<PatchBvh>(*r->surface, a->params.startLevel, bar.callback(), &interruptToken());
        nlohmann::json budget = nullptr;
        Remesh m;
        // The remeshing alone (all Mesh_3 runs of a budget fit), without the pipeline and the
        // analysis: what the benchmark compares with the sampling's and the rates' stage times.
        const auto t0 = std::chrono::steady_clock::now();
        try {
            if (*triangles > 0) {
                RemeshBudgetFit fit = fitRemeshBudget(*bvh, *r->lfs, *triangles, o, bar.callback(), &interruptToken());
                nlohmann::json probes = nlohmann::json::array();
                for (const auto& [s, n] : fit.probes) probes.push_back({{"size_scale", s}, {"triangles", n}});
                budget = {{"target", *triangles}, {"probes", probes}};
                m = std::move(fit.remesh);
                // Below what the surface allows (Mesh_3's coarsest mesh of it), as sample refuses
                // a budget below eps = 1: an error, not a mesh several times the budget and exit 0.
                const long got = long(m.vertices.triangles.size());
                if (double(got) > 1.5 * double(*triangles))
                    throw InputError("--triangles " + std::to_string(*triangles) + ": the remesh comes no closer than " +
                                     std::to_string(got) + " triangles; ask for at least that many");
            } else {
                m = remeshLimitSurface(*bvh, *r->lfs, o, bar.callback(), &interruptToken());
            }
        } catch (const RemeshTooLarge& e) {
            throw InputError(e.what() + lfsNearZeroHint(*a));
        }
        const double remeshSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const TriMesh mesh = m.vertices.mesh();
        const double D = r->surface->diameter();
        std::string text = "remesh (size " + std::to_string(m.sizeScale) + " lfs): " +
                           std::to_string(m.vertices.triangles.size()) + " triangles, " +
                           std::to_string(m.vertices.samples.size()) + " vertices; smallest angle " +
                           std::to_string(m.quality.minAngleDeg) + " deg, " +
                           std::to_string(100 * m.quality.fractionAtLeast25) + "% of triangles >= 25 deg; " +
                           (m.quality.closed && m.quality.manifold && m.quality.outward && !m.quality.selfIntersecting
                                ? "closed, manifold, outward, no self-intersections\n"
                                : "NOT closed/manifold/outward/intersection-free\n");
        nlohmann::json certificate = nullptr;
        if (o.certify && *triangles == 0) {
            const EpsCertificate& c = m.certificate;
            nlohmann::json perRound = nlohmann::json::array();
            for (const RemeshRound& rr : m.rounds)
                perRound.push_back({{"triangles", rr.triangles}, {"violations", rr.violations}, {"undecided", rr.undecided}});
            // Where the proof failed (the first few, in patch order), for a look in the explorer.
            nlohmann::json where = nlohmann::json::array();
            for (std::size_t i = 0; i < c.failures.size() && i < 20; ++i) {
                const EpsCertificateFailure& f = c.failures[i];
                where.push_back({{"patch", f.patch}, {"point", {f.p.x(), f.p.y(), f.p.z()}}, {"g", f.g},
                                 {"lfs", f.lfs}, {"violation", f.violation}});
            }
            certificate = {{"certified", c.certified()},
                           {"failures", where},
                           {"sub_patches_certified", c.subPatchesCertified},
                           {"sub_patches_within_delta", c.subPatchesExcluded},
                           {"violations", c.violations},
                           {"undecided", c.undecided},
                           {"evaluations", c.evaluations},
                           {"rounds", perRound}};
            text += c.certified() ? "eps certificate: proven an eps-sample of eps = " + std::to_string(o.eps) +
                                        " outside the delta-disks (" + std::to_string(m.rounds.size()) + " round" +
                                        (m.rounds.size() > 1 ? "s" : "") + ")\n"
                                  : "eps certificate: NOT proven after " + std::to_string(m.rounds.size()) +
                                        " rounds: " + std::to_string(c.violations) + " sub-patches violate, " +
                                        std::to_string(c.undecided) + " undecided (--rounds for more)\n";
        }
        nlohmann::json analysis = nullptr;
        std::optional<EpsAnalysis> an;
        if (*level > 0) {
            an = analyzeEpsSampling(*r->surface, m.vertices, *r->lfs, *level, bar.callback(), &interruptToken());
            analysis = analysisJson(*an, *level);
            // A budget chooses no eps: the measured ratio_max is the eps the mesh reaches.
            if (*triangles > 0) analysis.erase("violations");
            text += "analysis at level " + std::to_string(*level) + ": d(p,Q)/lfs(p) max " + std::to_string(an->maxRatio) +
                    (*triangles > 0 ? "\n"
                                    : "; violations of eps = " + std::to_string(o.eps) + ": " +
                                          std::to_string(an->violations) + "\n");
        }
        nlohmann::json j = {{"parameters", paramsJson(r->params)},
                            {"control_mesh", controlMeshJson(*r->mesh)},
                            {"remesh",
                             {{"size_scale", m.sizeScale},
                              {"facet_angle_bound", o.facetAngle},
                              {"domain_level", m.domainLevel},
                              {"triangles", m.vertices.triangles.size()},
                              {"vertices", m.vertices.samples.size()},
                              {"min_angle_deg", m.quality.minAngleDeg},
                              {"angle_q01_deg", m.quality.angleQ01},
                              {"fraction_min_angle_at_least_25", m.quality.fractionAtLeast25},
                              {"closed", m.quality.closed},
                              {"manifold", m.quality.manifold},
                              {"outward", m.quality.outward},
                              {"self_intersecting", m.quality.selfIntersecting},
                              {"max_projection_over_D", m.quality.maxProjection / D},
                              {"delta", m.singularRadius},
                              {"seconds", remeshSeconds}}},
                            {"certificate", certificate},
                            {"analysis", analysis},
                            {"triangle_budget", budget},
                            {"from_cache", r->axisFromCache},
                            {"timings_s", timingsJson(*r)},
                            {"peak_memory_mib", peakMemoryMiB()}};
        std::vector<std::string> files = {"remesh.obj", "summary.json"};
        std::optional<Tessellation> uniform;
        if (*triangles > 0) {
            // The seed's Fig. 1.1: next to it the uniform tessellation nearest in count, both
            // measured the same way.
            const int ul = uniformLevelForTriangles(int(faces), *triangles);
            uniform = tessellate(*r->surface, ul);
            const double hRemesh = hausdorffToSurface(*bvh, mesh, D), hUniform = hausdorffToSurface(*bvh, uniform->mesh(), D);
            // hausdorffToSurface is in model units; the summary, as its key says, in units of D.
            nlohmann::json u = {{"level", ul}, {"triangles", uniform->triangles.size()}, {"hausdorff_over_D", hUniform / D}};
            if (*level > 0) {
                EpsSampling us;
                us.singularRadius = m.singularRadius;
                for (const auto& v : uniform->vertices) us.samples.push_back({v.patch, v.u, v.v, v.geom.p, 0, 0.0});
                const EpsAnalysis ua = analyzeEpsSampling(*r->surface, us, *r->lfs, *level, bar.callback(), &interruptToken());
                u["ratio_max"] = ua.maxRatio;
                text += "uniform level " + std::to_string(ul) + " (" + std::to_string(uniform->triangles.size()) +
                        " triangles): d(p,Q)/lfs(p) max " + std::to_string(ua.maxRatio) + ", Hausdorff " +
                        std::to_string(hUniform / D) + " D; remesh Hausdorff " + std::to_string(hRemesh / D) + " D\n";
            }
            j["triangle_budget"]["uniform"] = u;
            j["remesh"]["hausdorff_over_D"] = hRemesh / D;
            if (an && an->maxRatio >= 1)
                j["triangle_budget"]["note"] = "budget too small for any eps <= 1: the mesh is lfs-graded, but its "
                                               "largest d(p,Q)/lfs(p) is " + std::to_string(an->maxRatio);
            files.push_back("uniform_mesh.obj");
        }
        bar.done();
        // Staged: the folder gets every file or, on an error or interrupt, none.
        StagedOutputFolder staged = stageOutDir(a->outDir);
        ObjWriteOptions w;
        w.header = "medialoop remesh: restricted Delaunay, facet size " + std::to_string(m.sizeScale) + " lfs";
        writeObj(staged.path("remesh.obj"), mesh, w);
        if (uniform) writeObj(staged.path("uniform_mesh.obj"), uniform->mesh());
        j["lfs_error"] = lfsErrorJson(*r);
        writeSummary(staged.path("summary.json"), j);
        publishOutDir(staged);
        std::string list;
        for (const auto& f : files) list += (list.empty() ? "" : ", ") + f;
        report(g, text + "wrote " + a->outDir + "/{" + list + "}\n", j);
    });
}

}  // namespace medialoop::cli
