// medialoop study tolerance MESH --tol-exps 3..15 --out DIR: the seed's convergence of medial
// points over the tolerance tau_mesh = D 10^-m (ch. 5.1.1, Figs. 5.2, 5.3): both spheres at
// every lifted control vertex, grown from scratch for each m, against their solution at the
// reference exponent (15), with the radius sensitivity 1 + |grad_q R| (Fig. 5.1, Eq. 5.2) of
// each, which bounds how far a closest-point error of tau can move the medial point.
#include "PipelineOptions.h"
#include "PlotScript.h"
#include "StudyLists.h"
#include "medialoop/base/AtomicFile.h"
#include "medialoop/base/Errors.h"
#include "medialoop/base/Geometry.h"
#include "medialoop/medial/ConvergenceStudy.h"
#include "medialoop/surface/PatchBvh.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#ifndef MEDIALOOP_TOLERANCE_PLOT_SCRIPT
#define MEDIALOOP_TOLERANCE_PLOT_SCRIPT "scripts/plot_tolerance.py"
#endif

namespace medialoop::cli {
namespace {

struct ToleranceArgs {
    std::string meshPath, outDir;
    std::string tolExps = "3..15";
    int referenceExp = 15;
    int startLevel = 16;
    int approxLevel = 6;
    std::string evaluator = "bfr";
    std::string search = "shrinking";
    bool noPlots = false;
};

// Within this many tau (1 + |grad R|): what the seed expects of a converging search, |m1 - m2|
// in the order of tau (ch. 5.1.1), with the radius's gain.
constexpr double kGainBound = 10;

void runTolerance(const ToleranceArgs& a, const GlobalOptions& g) {
    using Clock = std::chrono::steady_clock;
    checkRange(kTolExp, a.referenceExp);
    const std::vector<int> exps = parseIncreasingList(a.tolExps, "--tol-exps", kTolExp);
    if (exps.back() > a.referenceExp)
        throw InputError("--tol-exps: " + std::to_string(exps.back()) + " is above the reference exponent " +
                         std::to_string(a.referenceExp) + " (--reference-exp)");
    checkOutDir(a.outDir);
    const ValidatedMesh vm = loadMeshOrThrow(a.meshPath, g);
    const auto t0 = Clock::now();
    LimitSurface::Options so;
    so.evaluator = LimitSurface::parseEvaluator(a.evaluator);
    so.approxLevelSmooth = a.approxLevel;
    ProgressBar bar(!g.quiet);
    const LimitSurface surface(vm.mesh, so, bar.callback(), &interruptToken());
    const PatchBvh bvh(surface, a.startLevel, bar.callback(), &interruptToken());
    bar.done();
    const double setupSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
    const double D = surface.diameter();
    auto grow = [&](int m, double& seconds) {
        MedialSphereOptions o;
        o.startLevel = a.startLevel;
        o.tolExp = m;
        o.search = a.search == "bisection" ? RadiusSearch::Bisection : RadiusSearch::ShrinkingBall;
        const auto ts = Clock::now();
        ControlVertexSpheres s = growControlVertexSpheres(surface, bvh, o, &interruptToken());
        seconds = std::chrono::duration<double>(Clock::now() - ts).count();
        return s;
    };
    double refSeconds = 0;
    const ControlVertexSpheres reference = grow(a.referenceExp, refSeconds);

    std::ostringstream csv, pcsv;
    csv.precision(9);
    pcsv.precision(9);
    csv << "tol_exp,tau_over_D,pairs,rmse,rmse_inner,rmse_outer,max,median,p90,singular_pairs,rmse_nonsingular,"
           "max_nonsingular,within_10_tau_gain,seconds\n";
    pcsv << "tol_exp,vertex,side,status,deviation,radius_gradient\n";
    nlohmann::json rows = nlohmann::json::array();
    std::ostringstream text;
    text.precision(3);
    text << "medial points at " << reference.foot.size() << " control vertices vs m=" << a.referenceExp
         << " (RMSE in D; within: fraction of the spheres away from singular EVs within " << kGainBound
         << " tau (1 + |grad R|)):\n";
    for (int m : exps) {
        double seconds = refSeconds;
        const ControlVertexSpheres run = m == a.referenceExp ? reference : grow(m, seconds);
        const std::vector<MedialPointDeviation> dev = medialPointDeviations(run, reference);
        const double tau = tauMesh(D, m);
        double sIn = 0, sOut = 0, worst = 0, sReg = 0, worstReg = 0;
        std::size_t nIn = 0, nOut = 0, within = 0, nSingular = 0;
        std::vector<double> values;
        for (const auto& d : dev) {
            (d.side < 0 ? sIn : sOut) += d.deviation * d.deviation;
            ++(d.side < 0 ? nIn : nOut);
            worst = std::max(worst, d.deviation);
            values.push_back(d.deviation);
            // At a singular EV (valence 3, >= 7) the exact radius is 0 and the certified one is
            // what tau allows: it has no limit to converge to (docs/EV_STUDY.md).
            if (d.status == SphereStatus::Singular) {
                ++nSingular;
            } else {
                sReg += d.deviation * d.deviation;
                worstReg = std::max(worstReg, d.deviation);
                within += d.deviation <= kGainBound * tau * (1 + d.radiusGradient);
            }
            pcsv << m << ',' << d.vertex << ',' << (d.side < 0 ? "inner" : "outer") << ',' << toString(d.status) << ','
                 << d.deviation / D << ',' << d.radiusGradient << '\n';
        }
        std::sort(values.begin(), values.end());
        const double median = values.empty() ? 0.0 : values[values.size() / 2];
        const double p90 = values.empty() ? 0.0 : values[std::min(values.size() - 1, values.size() * 9 / 10)];
        const double rmse = rmsDeviation(dev) / D;
        const double rIn = nIn ? std::sqrt(sIn / double(nIn)) / D : 0.0, rOut = nOut ? std::sqrt(sOut / double(nOut)) / D : 0.0;
        const std::size_t nReg = dev.size() - nSingular;
        const double frac = nReg == 0 ? 1.0 : double(within) / double(nReg);
        const double rReg = nReg == 0 ? 0.0 : std::sqrt(sReg / double(nReg)) / D;
        csv << m << ',' << tau / D << ',' << dev.size() << ',' << rmse << ',' << rIn << ',' << rOut << ',' << worst / D
            << ',' << median / D << ',' << p90 / D << ',' << nSingular << ',' << rReg << ',' << worstReg / D << ',' << frac << ','
            << seconds << '\n';
        rows.push_back({{"tol_exp", m},
                        {"tau_over_D", tau / D},
                        {"pairs", dev.size()},
                        {"rmse_over_D", rmse},
                        {"rmse_inner_over_D", rIn},
                        {"rmse_outer_over_D", rOut},
                        {"max_over_D", worst / D},
                        {"median_over_D", median / D},
                        {"p90_over_D", p90 / D},
                        {"singular_pairs", nSingular},
                        {"rmse_nonsingular_over_D", rReg},
                        {"max_nonsingular_over_D", worstReg / D},
                        {"fraction_nonsingular_within_10_tau_gain", frac},
                        {"seconds", seconds}});
        text << "  m=" << m << ": RMSE " << rmse << " (without the " << nSingular << " at singular EVs " << rReg
             << "), max " << worst / D << ", median " << median / D << ", within " << frac << "  (" << seconds
             << " s)\n";
    }
    double gainMax = 0;
    for (const auto& d : medialPointDeviations(reference, reference)) gainMax = std::max(gainMax, d.radiusGradient);

    StagedOutputFolder staged = stageOutDir(a.outDir);
    writeTextFile(staged.path("tolerance.csv"), csv.str());
    writeTextFile(staged.path("tolerance_points.csv"), pcsv.str());
    std::string why;
    const bool plotted = !a.noPlots && runPlotScript(MEDIALOOP_TOLERANCE_PLOT_SCRIPT, "MEDIALOOP_TOLERANCE_PLOT_SCRIPT",
                                                     staged.staging(), why);
    if (!a.noPlots && !plotted && !g.quiet) std::fprintf(stderr, "medialoop: warning: plot skipped: %s\n", why.c_str());
    nlohmann::json j = {{"parameters",
                         {{"mesh", a.meshPath},
                          {"tol_exps", exps},
                          {"reference_exp", a.referenceExp},
                          {"start_level", a.startLevel},
                          {"evaluator", a.evaluator},
                          {"approx_level_smooth", a.approxLevel},
                          {"search", a.search}}},
                        {"control_mesh", controlMeshJson(vm)},
                        {"control_vertices", reference.foot.size()},
                        {"diameter", D},
                        {"radius_gradient_max", gainMax},
                        {"within_bound", "deviation <= 10 tau (1 + |grad_q R|), |grad_q R| of seed Eq. 5.2, over the spheres whose "
                                         "reference is not at a singular EV"},
                        {"units", "deviations in D (bounding-box diagonal); unbounded outer spheres left out"},
                        {"setup_seconds", setupSeconds},
                        {"rows", rows},
                        {"plots", plotted}};
    writeSummary(staged.path("summary.json"), j);
    publishOutDir(staged);
    text << "wrote " << a.outDir << "/{tolerance.csv, tolerance_points.csv, summary.json"
         << (plotted ? ", tolerance.png" : "") << "}\n";
    report(g, text.str(), j);
}

}  // namespace

void registerStudyTolerance(CLI::App* study, const GlobalOptions& g, Commands& cmds) {
    auto a = std::make_shared<ToleranceArgs>();
    auto* sub = study->add_subcommand(
        "tolerance", "Deviation of the medial points at the lifted control vertices from their solution at m = 15, per "
                     "tolerance exponent m (seed Figs. 5.2, 5.3), against the radius sensitivity 1 + |grad R| (Eq. 5.2)");
    sub->add_option("mesh", a->meshPath, "Control mesh (.obj, .off, .ply, .stl)")->required();
    sub->add_option("-o,--out", a->outDir, "Output folder")->required();
    sub->add_option("--tol-exps", a->tolExps, "Strictly increasing tolerance exponents m (tau = D 10^-m), "
                                              "comma-separated or A..B")
        ->capture_default_str();
    sub->add_option("--reference-exp", a->referenceExp, "Exponent of the reference solution")
        ->check(rangeOf(kTolExp))
        ->capture_default_str();
    sub->add_option("--start-level", a->startLevel, "Newton start-value tessellation level l'")
        ->check(rangeOf(kStartLevel))
        ->capture_default_str();
    sub->add_option("--approx-level", a->approxLevel, "Bfr smooth approximation level (Gregory end-cap depth)")
        ->check(rangeOf(kApproxLevel))
        ->capture_default_str();
    sub->add_option("--search", a->search, "Radius search: shrinking (fast) or bisection (the seed's)")
        ->check(CLI::IsMember({"shrinking", "bisection"}))
        ->capture_default_str();
    addEvaluatorOption(sub, a->evaluator);
    sub->add_flag("--no-plots", a->noPlots, "Write the CSVs and summary only");
    cmds.add(sub, [a, &g] { runTolerance(*a, g); });
}

}  // namespace medialoop::cli
