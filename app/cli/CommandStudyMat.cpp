// medialoop study mat MESH --spheres 50,100,200,500,1000 --out DIR: the inner medial mesh
// (medial-mesh) simplified to each sphere count by Q-MAT's sphere quadric error, and how well
// each envelope reconstructs the limit surface (medial/MedialEnvelope.h): the curve of error
// over spheres as Q-MAT's papers plot it, with the topology kept at every count.
#include "MedialMeshReport.h"
#include "PipelineOptions.h"
#include "ExternalProgram.h"
#include "PlotScript.h"
#include "SizeGuard.h"
#include "StudyLists.h"
#include "medialoop/base/AtomicFile.h"
#include "medialoop/base/Errors.h"
#include "medialoop/io/MedialMeshIO.h"
#include "medialoop/mesh/MeshIO.h"
#include "medialoop/medial/MedialMeshPruning.h"
#include "medialoop/medial/MedialMeshSimplification.h"
#include "medialoop/surface/Tessellation.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

#include <unistd.h>

#ifndef MEDIALOOP_MAT_PLOT_SCRIPT
#define MEDIALOOP_MAT_PLOT_SCRIPT "scripts/plot_mat.py"
#endif

namespace medialoop::cli {
namespace {

constexpr IntRange kSphereCount{"sphere count", 1, kMedialMeshSpheres.hi};

namespace fs = std::filesystem;

const char* kCsvHeader =
    "target,vertices,edges,triangles,euler_characteristic,components,self_intersections,hausdorff_D,"
    "surface_to_envelope_D,mean_surface_to_envelope_D,envelope_outside_D,seconds\n";

void csvRow(std::ostringstream& csv, const nlohmann::json& row) {
    const auto& t = row["topology"];
    const auto& e = row["envelope"];
    csv << row["target"].get<int>() << ',' << t["vertices"].get<int>() << ',' << t["edges"].get<int>() << ','
        << t["triangles"].get<int>() << ',' << t["euler_characteristic"].get<int>() << ',' << t["components"].get<int>() << ','
        << row["self_intersections"].get<long>() << ',' << e["hausdorff_D"].get<double>() << ','
        << e["surface_to_envelope_D"].get<double>() << ',' << e["mean_surface_to_envelope_D"].get<double>() << ','
        << e["envelope_outside_D"].get<double>() << ',' << row["seconds"].get<double>() << '\n';
}

// Q-MAT (Li et al. 2015; the public CMake fork's binary: QMAT 1 SURFACE.off MESH.ma N) on the
// same full medial mesh, in a scratch folder: it writes export_half___v_*.ma there.
struct QmatRun {
    std::string qmat;
    fs::path scratch;
    double timeout = 600;

    explicit QmatRun(std::string path) : qmat(std::move(path)) {
        if (::access(qmat.c_str(), X_OK) != 0) throw InputError("--qmat: not an executable program: " + qmat);
        std::string dir = (fs::temp_directory_path() / "medialoop-qmat-XXXXXX").string();
        if (!::mkdtemp(dir.data())) throw InputError("--qmat: cannot create a scratch folder in " + fs::temp_directory_path().string());
        scratch = dir;
    }
    ~QmatRun() {
        std::error_code ec;
        fs::remove_all(scratch, ec);
    }
    // The simplified mesh, or an error line.
    std::pair<std::optional<MedialMesh>, std::string> simplify(int target, double& seconds) {
        const fs::path work = scratch / ("n" + std::to_string(target));
        fs::create_directories(work / "data");  // its OBJ export goes to ./data
        const ProgramRun run = runProgram({qmat, "1", (scratch / "surface.off").string(), (scratch / "full.ma").string(),
                                           std::to_string(target)},
                                          work.string(), (work / "log.txt").string(), timeout);
        seconds = run.seconds;
        if (run.timedOut) return {std::nullopt, "timed out after " + std::to_string(int(timeout)) + " s"};
        if (run.exitCode != 0) return {std::nullopt, "exit " + std::to_string(run.exitCode)};
        for (const auto& e : fs::directory_iterator(work))
            if (e.path().filename().string().rfind("export_half___v_", 0) == 0 && e.path().extension() == ".ma") {
                try {
                    return {readMedialMeshMa(e.path().string()), ""};
                } catch (const InputError& err) {
                    return {std::nullopt, err.what()};
                }
            }
        return {std::nullopt, "no export_half___v_*.ma written"};
    }
};

void runStudyMat(PipelineArgs& a, const std::string& counts, int envelopeLevel, bool noPlots, const std::string& qmat,
                 const GlobalOptions& g) {
    using Clock = std::chrono::steady_clock;
    const std::vector<int> targets = parseIncreasingList(counts, "--spheres", kSphereCount);
    std::optional<QmatRun> baseline;
    if (!qmat.empty()) baseline.emplace(qmat);
    a.params.computeSampling = false;
    checkOutDir(a.outDir);
    const int sampleLevel = envelopeLevel > 0 ? envelopeLevel : std::clamp(2 * a.params.level, 8, 64);
    auto r = runWithProgress(a, g);
    checkCountLimit("--envelope-level", std::to_string(sampleLevel),
                    uniformTessellationVertices(double(r->mesh->mesh.points.size()), double(r->mesh->mesh.faces.size()), sampleLevel),
                    "samples", a.force);
    ProgressBar bar(!g.quiet);
    const MedialMesh full = buildPrunedMedialMesh(*r->foot, *r->spheres, MedialSide::Inner, a.params.medialMeshPruneAngle, nullptr,
                                                  nullptr, bar.callback(), &interruptToken());
    std::string text = "study mat of " + a.params.meshPath + " at l=" + std::to_string(a.params.level) + "\n";
    nlohmann::json rows = nlohmann::json::array();
    std::ostringstream csv, qcsv;
    csv.precision(9);
    qcsv.precision(9);
    csv << kCsvHeader;
    qcsv << kCsvHeader;
    auto measure = [&](int target, const MedialMesh& mesh, double seconds, const std::string& who) {
        nlohmann::json row = measureMedialMesh(mesh, MedialSide::Inner, *r->surface, sampleLevel,
                                               (who + (target > 0 ? " N=" + std::to_string(target) : " full")).c_str(), text);
        row["target"] = target;
        row["seconds"] = seconds;
        return row;
    };
    auto add = [&](int target, const MedialMesh& mesh, double seconds) {
        rows.push_back(measure(target, mesh, seconds, "medialoop"));
        csvRow(csv, rows.back());
    };
    nlohmann::json qrows = nlohmann::json::array();
    if (baseline) {
        writeMesh((baseline->scratch / "surface.off").string(), tessellate(*r->surface, sampleLevel).mesh());
        writeMedialMeshMa((baseline->scratch / "full.ma").string(), full);
    }
    add(0, full, 0);
    for (int target : targets) {
        const auto t0 = Clock::now();
        MedialSimplificationOptions o;
        o.targetVertices = target;
        MedialSimplificationStatistics stats;
        const MedialMesh simple = simplifyMedialMesh(full, o, &stats, &interruptToken());
        add(target, simple, std::chrono::duration<double>(Clock::now() - t0).count());
        rows.back()["reached_target"] = stats.reachedTarget;
        if (baseline) {
            double seconds = 0;
            auto [mesh, why] = baseline->simplify(target, seconds);
            if (mesh) {
                qrows.push_back(measure(target, *mesh, seconds, "Q-MAT"));
                csvRow(qcsv, qrows.back());
            } else {
                qrows.push_back({{"target", target}, {"error", why}, {"seconds", seconds}});
                text += "  Q-MAT N=" + std::to_string(target) + ": " + why + "\n";
            }
        }
    }
    bar.done();
    StagedOutputFolder staged = stageOutDir(a.outDir);
    writeTextFile(staged.path("mat.csv"), csv.str());
    if (baseline) writeTextFile(staged.path("qmat.csv"), qcsv.str());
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
                        {"qmat", baseline ? nlohmann::json{{"program", qmat}, {"rows", qrows}} : nlohmann::json()},
                        {"timings_s", timingsJson(*r)}};
    writeSummary(staged.path("summary.json"), j);
    publishOutDir(staged);
    report(g, text + "wrote " + a.outDir + "/{mat.csv, " + (baseline ? "qmat.csv, " : "") + "summary.json" +
                  (plotted ? ", mat.png" : "") + "}\n",
           j);
}

}  // namespace

void registerStudyMat(CLI::App* study, const GlobalOptions& g, Commands& cmds) {
    auto a = std::make_shared<PipelineArgs>();
    auto counts = std::make_shared<std::string>("50,100,200,500,1000");
    auto envelopeLevel = std::make_shared<int>(0);
    auto noPlots = std::make_shared<bool>(false);
    auto qmat = std::make_shared<std::string>();
    auto* sub = study->add_subcommand(
        "mat", "The inner medial mesh simplified to each sphere count (Q-MAT's sphere quadric error, topology kept): "
               "the envelope's Hausdorff error to the limit surface per count (mat.csv, mat.png)");
    addPipelineOptions(sub, *a, false);
    sub->add_option("--spheres", *counts, "Strictly increasing sphere counts, comma-separated or A..B")->capture_default_str();
    sub->add_option("--envelope-level", *envelopeLevel,
                    "Tessellation level of the surface samples the error is measured on (0: 2 l, at least 8)")
        ->check(rangeOf(kTessellationLevel));
    sub->add_option("--prune", a->params.medialMeshPruneAngle,
                    "Prune the full mesh where its spheres see their touch points under less than this many degrees (0: not)")
        ->check(CLI::Range(0.0, 179.0))
        ->capture_default_str();
    sub->add_flag("--no-plots", *noPlots, "Write the CSV and summary only");
    sub->add_option("--qmat", *qmat,
                    "Also Q-MAT on the same full medial mesh and counts, measured the same way (its binary, built from "
                    "its public source outside the project: bench/qmat.sh): qmat.csv");
    cmds.add(sub, [=, &g] { runStudyMat(*a, *counts, *envelopeLevel, *noPlots, *qmat, g); });
}

}  // namespace medialoop::cli
