// medialoop study ev: maximal radii and lfs on rays toward every extraordinary vertex, per
// evaluator, with log-log fits against Loop's eigen-analysis (core: medial/EvStudy.h).
#include "PipelineOptions.h"
#include "PlotScript.h"
#include "medialoop/base/AtomicFile.h"
#include "medialoop/base/Errors.h"
#include "medialoop/medial/EvStudy.h"
#include "medialoop/surface/PatchBvh.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

#ifndef MEDIALOOP_PLOT_SCRIPT
#define MEDIALOOP_PLOT_SCRIPT "scripts/plot_study.py"
#endif

namespace medialoop::cli {
namespace {

using Clock = std::chrono::steady_clock;

struct StudyArgs {
    std::string meshPath, outDir;
    std::string evaluators = "exact,bfr:1,bfr:2,bfr:3,bfr:4,bfr:5,bfr:6,bfr:7,bfr:8,bfr:9,bfr:10";
    int level = 4;
    int startLevel = 8;
    int tolExp = 12;    // the ray spheres: their radii go far below the default tau_mesh
    int maTolExp = 6;   // the pipeline's MA (lfs)
    int singularRings = PipelineParams{}.singularRings;  // the MA's foot rings toward singular EVs
    int maxEvs = 200;  // all EVs of meshes up to 200 (hand480: 150 EVs, 42 s on 2 cores)
    int finestExp = 20;
    int fitOctaves = 10;
    bool noCache = false;
    bool noPlots = false;
    std::string cacheDir;
};

std::string num(double x) {
    if (std::isnan(x)) return "nan";
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", x);
    return buf;
}

double median(std::vector<double> v) {
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void runStudy(const StudyArgs& a, const GlobalOptions& g) {
    const auto t0 = Clock::now();
    // Every parameter first: nothing is written for an impossible one.
    std::vector<EvEvaluator> evaluators;
    {
        std::stringstream ss(a.evaluators);
        for (std::string item; std::getline(ss, item, ',');)
            if (!item.empty()) evaluators.push_back(parseEvEvaluator(item));
        if (evaluators.empty()) throw InputError("--evaluators: no evaluator given");
    }
    if (a.fitOctaves < 2 || a.fitOctaves >= a.finestExp)
        throw InputError("--fit-octaves must be in [2, " + std::to_string(a.finestExp - 1) + "], got " +
                         std::to_string(a.fitOctaves));
    const ValidatedMesh vm = loadMeshOrThrow(a.meshPath, g);
    const std::vector<ExtraordinaryVertex> evs = selectStudyVertices(vm.mesh, a.maxEvs);
    if (evs.empty()) throw InputError(a.meshPath + " has no extraordinary vertices (every valence is 6)");
    const std::vector<EvRay> rays = evRays(vm.mesh, evs);

    EvStudyOptions so;
    so.finestExp = a.finestExp;
    so.fitOctaves = a.fitOctaves;
    so.spheres.startLevel = a.startLevel;
    so.spheres.tolExp = a.tolExp;
    const double rhoLo = std::ldexp(1.0, -a.finestExp), rhoHi = std::ldexp(1.0, -(a.finestExp - a.fitOctaves));

    std::ostringstream csv, fitCsv;
    csv << "vertex,valence,evaluator,side,rho,radius,lfs\n";
    fitCsv << "vertex,valence,evaluator,side,exponent,theory\n";
    // valence -> evaluator -> side -> fitted exponents over that valence's EVs
    std::map<int, std::map<std::string, std::map<std::string, std::vector<double>>>> table;
    std::map<int, std::map<std::string, double>> theoryOf;
    nlohmann::json timings = nlohmann::json::object();
    double diameter = 0;
    for (const EvEvaluator& ev : evaluators) {
        const auto te = Clock::now();
        PipelineParams p;
        p.meshPath = a.meshPath;
        p.level = a.level;
        p.startLevel = a.startLevel;
        p.tolExp = a.maTolExp;
        p.singularRings = a.singularRings;
        p.evaluator = ev.evaluator;
        if (ev.evaluator == LimitSurface::Evaluator::Bfr) p.approxLevelSmooth = ev.approxLevel;
        p.computeSampling = false;
        p.useCache = !a.noCache;
        p.cacheDir = a.cacheDir;
        ProgressBar bar(!g.quiet);
        auto r = runPipeline(p, nullptr, bar.callback(), &interruptToken());
        if (r->cancelled) throw Interrupted();
        bar.done();
        if (!r->error.empty()) throw InputError(r->error);
        std::shared_ptr<const PatchBvh> bvh = r->bvh;
        if (!bvh) bvh = std::make_shared<PatchBvh>(*r->surface, a.startLevel);
        const auto tr = Clock::now();
        const std::vector<EvCurve> curves = studyRays(*r->surface, *bvh, r->lfs.get(), rays, so);
        diameter = r->surface->diameter();
        const std::string name = ev.name();
        timings[name] = {{"pipeline_s", std::chrono::duration<double>(tr - te).count()},
                         {"rays_s", std::chrono::duration<double>(Clock::now() - tr).count()},
                         {"axis_from_cache", r->axisFromCache}};
        for (const EvCurve& c : curves) {
            const int n = c.eigen.valence;
            std::vector<double> minSide(c.rho.size());
            for (std::size_t k = 0; k < c.rho.size(); ++k) {
                minSide[k] = std::min(c.inner[k], c.outer[k]);
                for (int s = 0; s < 2; ++s)
                    csv << c.vertex << ',' << n << ',' << name << ',' << (s ? "outer" : "inner") << ','
                        << num(c.rho[k]) << ',' << num(s ? c.outer[k] : c.inner[k]) << ',' << num(c.lfs[k]) << '\n';
            }
            const double theory = theoryExponent(c.eigen, ev.approxLevel, rhoLo, rhoHi);
            theoryOf[n][name] = theory;
            const std::pair<const char*, const std::vector<double>*> sides[] = {
                {"inner", &c.inner}, {"outer", &c.outer}, {"min", &minSide}};
            for (const auto& [side, radius] : sides) {
                const LogLogFit f = fitLogLog(c.rho, *radius, rhoLo, rhoHi);
                fitCsv << c.vertex << ',' << n << ',' << name << ',' << side << ',' << num(f.exponent) << ','
                       << num(theory) << '\n';
                table[n][name][side].push_back(f.exponent);
            }
        }
    }

    nlohmann::json perValence = nlohmann::json::array();
    std::ostringstream text;
    text << "EV study of " << a.meshPath << ": " << evs.size() << " EVs, rho = 2^-1 .. 2^-" << a.finestExp
         << ", fit over rho in [2^-" << a.finestExp << ", 2^-" << (a.finestExp - a.fitOctaves) << "]\n"
         << "median fitted exponent of radius ~ rho^x (inner / outer / min) vs theory:\n";
    for (const auto& [n, byEval] : table) {
        const LoopEigenstructure e = loopEigenstructure(n);
        int count = 0;
        for (const auto& ev : evs) count += ev.eigen.valence == n;
        nlohmann::json ej = nlohmann::json::object();
        text << "  valence " << n << " (" << count << " EV" << (count == 1 ? "" : "s") << ", "
             << (e.boundedCurvature ? "bounded" : "singular") << ", alpha " << num(e.alpha) << ")\n";
        for (const EvEvaluator& ev : evaluators) {
            const std::string name = ev.name();
            const auto& sides = byEval.at(name);
            nlohmann::json sj = {{"theory", theoryOf[n][name]}};
            text << "    " << name << ":";
            for (const char* side : {"inner", "outer", "min"}) {
                const double m = median(sides.at(side));
                sj[side] = std::isnan(m) ? nlohmann::json(nullptr) : nlohmann::json(m);
                char buf[64];
                std::snprintf(buf, sizeof buf, " %7.3f", m);
                text << buf;
            }
            text << "   theory " << num(theoryOf[n][name]) << "\n";
            ej[name] = sj;
        }
        perValence.push_back({{"valence", n},
                              {"evs", count},
                              {"lambda1", e.lambda1},
                              {"mu", e.mu},
                              {"nu", e.nu},
                              {"alpha", e.alpha},
                              {"bounded_curvature", e.boundedCurvature},
                              {"theory_exact", e.boundedCurvature ? 0.0 : std::log2(e.nu / (e.lambda1 * e.lambda1))},
                              {"median_exponent", ej}});
    }
    nlohmann::json evList = nlohmann::json::array();
    for (const EvRay& r : rays)
        evList.push_back({{"vertex", r.vertex}, {"valence", r.eigen.valence}, {"patch", r.patch}, {"corner", r.corner}});
    std::vector<std::string> names;
    for (const auto& ev : evaluators) names.push_back(ev.name());

    StagedOutputFolder staged = stageOutDir(a.outDir);
    auto out = [&](const char* f) { return staged.path(f); };
    writeTextFile(out("ev.csv"), csv.str());
    writeTextFile(out("ev_fit.csv"), fitCsv.str());
    const auto tp = Clock::now();
    std::string why;
    const bool plotted = !a.noPlots && runPlotScript(MEDIALOOP_PLOT_SCRIPT, "MEDIALOOP_PLOT_SCRIPT", staged.staging(), why);
    if (!a.noPlots && !plotted) std::cerr << "medialoop: warning: plots skipped: " << why << "\n";
    timings["plots_s"] = std::chrono::duration<double>(Clock::now() - tp).count();
    timings["total_s"] = std::chrono::duration<double>(Clock::now() - t0).count();
    nlohmann::json j = {{"parameters",
                         {{"mesh", a.meshPath},
                          {"evaluators", names},
                          {"level", a.level},
                          {"start_level", a.startLevel},
                          {"tol_exp", a.tolExp},
                          {"ma_tol_exp", a.maTolExp},
                          {"singular_rings", a.singularRings},
                          {"max_evs", a.maxEvs},
                          {"rho_min", rhoLo},
                          {"rho_max", 0.5},
                          {"fit_rho", {rhoLo, rhoHi}},
                          {"units", "radius and lfs in D (bounding-box diagonal)"},
                          {"diameter", diameter}}},
                        {"control_mesh", controlMeshJson(vm)},
                        {"studied_evs", evList},
                        {"per_valence", perValence},
                        {"plots", plotted},
                        {"timings_s", timings}};
    writeSummary(out("summary.json"), j);
    publishOutDir(staged);
    text << "wrote " << a.outDir << "/{ev.csv, ev_fit.csv, summary.json" << (plotted ? ", ev_valence_*.png" : "")
         << "}\n";
    report(g, text.str(), j);
}

}  // namespace

void registerStudy(CLI::App& app, const GlobalOptions& g, Commands& cmds) {
    auto* study = app.add_subcommand("study", "Numerical studies of the limit surface's medial axis");
    study->require_subcommand(1);
    auto a = std::make_shared<StudyArgs>();
    auto* sub = study->add_subcommand(
        "ev", "Maximal radii and lfs on rays toward every extraordinary vertex, per evaluator, vs Loop's eigen-analysis");
    sub->add_option("mesh", a->meshPath, "Control mesh (.obj, .off, .ply, .stl)")->required();
    sub->add_option("-o,--out", a->outDir, "Output folder")->required();
    sub->add_option("--evaluators", a->evaluators, "Comma-separated: exact, bfr:A (A = Bfr approximation level)")
        ->capture_default_str();
    sub->add_option("-l,--level", a->level, "Foot-point level l of the MA whose lfs is sampled")
        ->check(rangeOf(kFootLevel))
        ->capture_default_str();
    sub->add_option("--start-level", a->startLevel, "Newton start-value level l'")
        ->check(rangeOf(kStartLevel))
        ->capture_default_str();
    sub->add_option("-m,--tol-exp", a->tolExp, "Tolerance exponent of the ray spheres: tau = D 10^-m")
        ->check(rangeOf(kTolExp))
        ->capture_default_str();
    sub->add_option("--singular-rings", a->singularRings, "Foot-point rings of the MA toward singular EVs (0: uniform)")
        ->check(rangeOf(kSingularRings))
        ->capture_default_str();
    sub->add_option("--ma-tol-exp", a->maTolExp, "Tolerance exponent of the MA (lfs)")
        ->check(rangeOf(kTolExp))
        ->capture_default_str();
    sub->add_option("--max-evs", a->maxEvs, "Study at most N EVs, at least one per valence (0: all)")
        ->check(medialoop::cli::nonNegativeNumber())
        ->capture_default_str();
    sub->add_option("--finest", a->finestExp, "Finest rho = 2^-K")->check(CLI::Range(4, 30))->capture_default_str();
    sub->add_option("--fit-octaves", a->fitOctaves, "Fit over the finest N octaves of rho")->capture_default_str();
    sub->add_flag("--no-plots", a->noPlots, "Write the CSVs and summary only");
    sub->add_flag("--no-cache", a->noCache, "Recompute the medial axis even if cached");
    sub->add_option("--cache-dir", a->cacheDir, "Medial-axis cache folder (default: ~/.cache/medialoop)");
    cmds.add(sub, [a, &g] { runStudy(*a, g); });
    registerStudyCompare(study, g, cmds);
    registerStudyConvergence(study, g, cmds);
    registerStudyTolerance(study, g, cmds);
    registerStudyMat(study, g, cmds);
    registerStudyTorus(study, g, cmds);
}

}  // namespace medialoop::cli
