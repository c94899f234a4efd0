// medialoop study compare MESH --levels 2,4,8 --out DIR: the seed's Table 5.2. The inner MA of
// every method (the smooth one and the baselines on the same foot points) at every level,
// against the smooth method's at a reference level: Chamfer distance (RMS both ways) between
// the soups sampled by area, with time and memory per run.
#include "PipelineOptions.h"
#include "PlotScript.h"
#include "SizeGuard.h"
#include "StudyLists.h"
#include "medialoop/base/AtomicFile.h"
#include "medialoop/base/Errors.h"
#include "medialoop/medial/SoupDistance.h"

#include <algorithm>
#include <chrono>
#include <sstream>

namespace medialoop::cli {
namespace {

struct CompareArgs {
    PipelineArgs pipeline;  // mesh, out, l', m, evaluator, cache
    std::string levels = "2,4,8";
    int referenceLevel = 12;
    std::string methods = "smooth,poles,shrinking-points,power-shape";
    std::size_t points = 1000000;
    bool noPlots = false;
};

std::vector<int> parseLevels(const std::string& text) {
    std::vector<int> out;
    std::stringstream ss(text);
    for (std::string item; std::getline(ss, item, ',');) {
        if (item.empty()) continue;
        std::size_t used = 0;
        int l = 0;
        try {
            l = std::stoi(item, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != item.size()) throw InputError("--levels: '" + item + "' is not an integer");
        checkRange(kFootLevel, l);
        out.push_back(l);
    }
    if (out.empty()) throw InputError("--levels: no level given");
    return out;
}

void runCompare(CompareArgs& a, const GlobalOptions& g) {
    using Clock = std::chrono::steady_clock;
    const std::vector<int> levels = parseLevels(a.levels);
    const std::vector<MedialMethod> methods = parseMethodList(a.methods);
    checkRange(kFootLevel, a.referenceLevel);
    checkOutDir(a.pipeline.outDir);
    checkFootLevelSize(a.pipeline.params.meshPath, "--reference-level", a.referenceLevel, a.pipeline.force);
    checkFootLevelSize(a.pipeline.params.meshPath, "--levels", *std::max_element(levels.begin(), levels.end()), a.pipeline.force);

    auto runOne = [&](MedialMethod m, int level, double& seconds) {
        PipelineArgs p = a.pipeline;
        p.params.level = level;
        p.params.computeSampling = false;
        p.method = toString(m);
        const auto t0 = Clock::now();
        auto r = runWithProgress(p, g);
        seconds = std::chrono::duration<double>(Clock::now() - t0).count();
        return r;
    };
    double refSeconds = 0;
    const auto reference = runOne(MedialMethod::Smooth, a.referenceLevel, refSeconds);
    const double D = reference->surface->diameter();
    // Its tree and samples serve every row (seed 2: what chamferDistance(.., seed 1) draws on it).
    const ChamferReference referenceSoup(reference->axis->inner, a.points, 2, &interruptToken());

    std::ostringstream csv;
    csv.precision(9);
    csv << "method,level,foot_points,chamfer_rms_to_reference,chamfer_rms_from_reference,seconds,peak_memory_mib\n";
    nlohmann::json rows = nlohmann::json::array();
    std::ostringstream text;
    text.precision(3);
    text << "inner MA vs smooth l=" << a.referenceLevel << " (RMS in D, to / from the reference):\n";
    for (MedialMethod m : methods)
        for (int level : levels) {
            double seconds = 0;
            const auto r = runOne(m, level, seconds);
            const ChamferDistance c = referenceSoup.distanceTo(r->axis->inner, 1, &interruptToken());
            const double mem = peakMemoryMiB();
            csv << toString(m) << "," << level << "," << r->foot->vertices.size() << "," << c.rmsAToB / D << ","
                << c.rmsBToA / D << "," << seconds << "," << mem << "\n";
            rows.push_back({{"method", toString(m)},
                            {"level", level},
                            {"foot_points", r->foot->vertices.size()},
                            {"chamfer_rms_to_reference_over_D", c.rmsAToB / D},
                            {"chamfer_rms_from_reference_over_D", c.rmsBToA / D},
                            {"seconds", seconds},
                            {"from_cache", r->axisFromCache},
                            {"peak_memory_mib_so_far", mem}});
            text << "  " << toString(m) << " l=" << level << ": " << c.rmsAToB / D << " / " << c.rmsBToA / D << "  ("
                 << seconds << " s)\n";
        }

    StagedOutputFolder staged = stageOutDir(a.pipeline.outDir);
    writeTextFile(staged.path("compare.csv"), csv.str());
    std::string why;
    const bool plotted = !a.noPlots && runPlotScript(MEDIALOOP_COMPARE_PLOT_SCRIPT, "MEDIALOOP_COMPARE_PLOT_SCRIPT",
                                                     staged.staging(), why);
    if (!a.noPlots && !plotted && !g.quiet) std::fprintf(stderr, "medialoop: warning: plot skipped: %s\n", why.c_str());
    nlohmann::json j = {{"parameters", paramsJson(reference->params)},
                        {"levels", levels},
                        {"reference_level", a.referenceLevel},
                        {"reference_seconds", refSeconds},
                        {"points_per_soup", a.points},
                        {"side", "inner"},
                        {"units", "Chamfer RMS in D (bounding-box diagonal)"},
                        {"rows", rows},
                        {"plots", plotted}};
    writeSummary(staged.path("summary.json"), j);
    publishOutDir(staged);
    text << "wrote " << a.pipeline.outDir << "/{compare.csv, summary.json" << (plotted ? ", compare.png" : "") << "}\n";
    report(g, text.str(), j);
}

}  // namespace

void registerStudyCompare(CLI::App* study, const GlobalOptions& g, Commands& cmds) {
    auto a = std::make_shared<CompareArgs>();
    auto* sub = study->add_subcommand(
        "compare", "Chamfer distance of each method's inner MA soup, per level, to the smooth method's at a reference "
                   "level (seed Table 5.2), with time and memory");
    addPipelineOptions(sub, a->pipeline, false);
    sub->remove_option(sub->get_option("--method"));
    sub->remove_option(sub->get_option("--level"));
    sub->add_option("--levels", a->levels, "Comma-separated foot-point levels")->capture_default_str();
    sub->add_option("--reference-level", a->referenceLevel, "Level of the smooth reference MA")
        ->check(rangeOf(kFootLevel))
        ->capture_default_str();
    sub->add_option("--methods", a->methods, "Comma-separated: smooth, poles, shrinking-points, power-shape")->capture_default_str();
    sub->add_option("--points", a->points, "Area samples per soup")
        ->check(CLI::Range(std::size_t(1000), std::size_t(100000000)))
        ->capture_default_str();
    sub->add_flag("--no-plots", a->noPlots, "Write the CSV and summary only");
    cmds.add(sub, [a, &g] { runCompare(*a, g); });
}

}  // namespace medialoop::cli
