#pragma once
// What every subcommand shares: global options, progress bar, JSON summary, mesh loading.
#include "medialoop/mesh/MeshValidation.h"
#include "ParameterValidators.h"
#include "medialoop/base/Progress.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <memory>
#include <mutex>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace medialoop::cli {

struct GlobalOptions {
    bool json = false;
    bool quiet = false;
    bool progress = false;  // --progress: percent lines on stderr even when it is not a terminal
    int threads = 0;  // 0: all cores
};

// Cancelled by SIGINT / SIGTERM (installInterruptHandlers): every long stage checks it, so an
// interrupted command stops within a progress step, writes nothing and exits 130.
CancelToken& interruptToken();
void installInterruptHandlers();
// Throws Interrupted if a signal arrived.
void checkInterrupted();
struct Interrupted : std::runtime_error {
    Interrupted() : std::runtime_error("interrupted") {}
};

// Draws a one-line progress bar on stderr once a stage has run for a second (or
// $MEDIALOOP_PROGRESS_AFTER seconds). When stderr is
// not a terminal it prints one "STAGE ..." line per slow stage, or, after
// setProgressLines(true) (--progress), a line "medialoop: STAGE NN% (T s, about R s left)" per
// 10 percent. Both give the time left once a stage is 5 % done (secondsLeft).
void setProgressLines(bool on);
// Time left in a stage at FRACTION done after ELAPSED seconds, at its rate so far; -1 below
// 5 % or at the end.
double secondsLeft(double elapsed, double fraction);
class ProgressBar {
public:
    explicit ProgressBar(bool enabled);
    ~ProgressBar();
    ProgressCallback callback();
    void done();
private:
    void draw(const std::string& stage, double fraction);
    bool enabled_;
    bool tty_;
    double after_;  // seconds a stage runs before it draws (MEDIALOOP_PROGRESS_AFTER, default 1)
    std::mutex mutex_;
    std::string stage_;
    std::chrono::steady_clock::time_point stageStart_;
    bool drawn_ = false;
    int lastTenth_ = -1;  // progress lines: the last 10 % step printed
};

// Loads and validates a control mesh; prints repair warnings to stderr.
ValidatedMesh loadMeshOrThrow(const std::string& path, const GlobalOptions& g);

// Prints TEXT (human) or the JSON summary (with --json) to stdout.
void report(const GlobalOptions& g, const std::string& text, const nlohmann::json& summary);

std::string formatStatistics(const MeshStatistics& s);
nlohmann::json statisticsJson(const MeshStatistics& s);

// Extraordinary vertices by valence with Loop's eigenstructure (mesh/ExtraordinaryVertices.h):
// lambda1, mu, alpha, bounded curvature or singular, and the vertex indices.
nlohmann::json extraordinaryJson(const TriMesh& mesh);
std::string formatExtraordinary(const TriMesh& mesh);
// statisticsJson plus extraordinaryJson: the "control_mesh" entry of every summary.json.
nlohmann::json controlMeshJson(const ValidatedMesh& vm);

// Subcommand registration: each adds its CLI::App and the function that runs it once
// parsing (and the global options) are complete.
struct Commands {
    std::vector<std::pair<CLI::App*, std::function<void()>>> entries;
    void add(CLI::App* sub, std::function<void()> run) { entries.emplace_back(sub, std::move(run)); }
};
void registerValidate(CLI::App& app, const GlobalOptions& g, Commands& cmds);
void registerGenerate(CLI::App& app, const GlobalOptions& g, Commands& cmds);
void registerMeshOps(CLI::App& app, const GlobalOptions& g, Commands& cmds);
void registerTessellate(CLI::App& app, const GlobalOptions& g, Commands& cmds);
void registerBench(CLI::App& app, const GlobalOptions& g, Commands& cmds);
void registerAxis(CLI::App& app, const GlobalOptions& g, Commands& cmds);
void registerMedialMesh(CLI::App& app, const GlobalOptions& g, Commands& cmds);
void registerSample(CLI::App& app, const GlobalOptions& g, Commands& cmds);
void registerAnalyze(CLI::App& app, const GlobalOptions& g, Commands& cmds);
void registerStudy(CLI::App& app, const GlobalOptions& g, Commands& cmds);
void registerRates(CLI::App& app, const GlobalOptions& g, Commands& cmds);
void registerRemesh(CLI::App& app, const GlobalOptions& g, Commands& cmds);
void registerStudyCompare(CLI::App* study, const GlobalOptions& g, Commands& cmds);  // under `study`
void registerStudyConvergence(CLI::App* study, const GlobalOptions& g, Commands& cmds);  // under `study`
void registerStudyTolerance(CLI::App* study, const GlobalOptions& g, Commands& cmds);    // under `study`
void registerStudyTorus(CLI::App* study, const GlobalOptions& g, Commands& cmds);        // under `study`
void registerStudyMat(CLI::App* study, const GlobalOptions& g, Commands& cmds);          // under `study`
void registerEvaluate(CLI::App& app, const GlobalOptions& g, Commands& cmds);

}  // namespace medialoop::cli
