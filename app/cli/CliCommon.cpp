#include "CliCommon.h"

#include "medialoop/mesh/ExtraordinaryVertices.h"

#include <atomic>
#include <csignal>
#include <unistd.h>

#include <map>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace medialoop::cli {

CancelToken& interruptToken() {
    static CancelToken token;
    return token;
}

namespace {
extern "C" void onInterrupt(int) { interruptToken().cancel(); }  // an atomic store: signal-safe
}  // namespace

void installInterruptHandlers() {
    struct sigaction sa {};
    sa.sa_handler = onInterrupt;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
}

void checkInterrupted() {
    if (interruptToken().cancelled()) throw Interrupted();
}

static std::atomic<bool> progressLines{false};
void setProgressLines(bool on) { progressLines = on; }

double secondsLeft(double elapsed, double fraction) {
    // Stages report work items done; below 5 % (or after 100 %) the rate says too little.
    if (!(fraction >= 0.05) || !(fraction < 1.0)) return -1;
    return elapsed * (1 - fraction) / fraction;
}

namespace {
// A stage draws once it has run this long, so quick stages stay silent. Tests set
// MEDIALOOP_PROGRESS_AFTER=0: how fast a machine is must not decide what a log shows.
double progressAfterSeconds() {
    const char* env = std::getenv("MEDIALOOP_PROGRESS_AFTER");
    if (!env || !*env) return 1.0;
    char* end = nullptr;
    const double s = std::strtod(env, &end);
    return (*end == '\0' && s >= 0 && s < 1e6) ? s : 1.0;
}
}  // namespace

ProgressBar::ProgressBar(bool enabled)
    : enabled_(enabled), tty_(isatty(STDERR_FILENO)), after_(progressAfterSeconds()) {}
ProgressBar::~ProgressBar() { done(); }

ProgressCallback ProgressBar::callback() {
    if (!enabled_) return {};
    return [this](const std::string& stage, double f) { draw(stage, f); };
}

void ProgressBar::draw(const std::string& stage, double fraction) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto now = std::chrono::steady_clock::now();
    if (stage != stage_) {
        if (drawn_ && tty_) std::fputc('\n', stderr);
        drawn_ = false;
        lastTenth_ = -1;
        stage_ = stage;
        stageStart_ = now;
    }
    double elapsed = std::chrono::duration<double>(now - stageStart_).count();
    if (elapsed < after_) return;
    const double left = secondsLeft(elapsed, fraction);
    char eta[48] = "";
    if (left >= 0) std::snprintf(eta, sizeof eta, ", about %.0f s left", left);
    if (!tty_ && progressLines) {
        // Logs that asked for progress: a line per 10 % of a slow stage, its last at 100 %.
        const int tenth = int(fraction * 10 + 1e-9);
        if (tenth > lastTenth_) {
            std::fprintf(stderr, "medialoop: %s %3d%% (%.1f s%s)\n", stage.c_str(), tenth * 10, elapsed,
                         tenth < 10 ? eta : "");
            lastTenth_ = tenth;
        }
        drawn_ = true;
        return;
    }
    if (!tty_) {
        // Logs get one line per stage that is slow enough to be worth a bar.
        if (!drawn_) std::fprintf(stderr, "%s ...\n", stage.c_str());
        drawn_ = true;
        return;
    }
    const int width = 30;
    int filled = int(fraction * width + 0.5);
    std::fprintf(stderr, "\r%-16s [%.*s%*s] %3d%% %6.1fs%-24s", stage.c_str(), filled,
                 "##############################", width - filled, "", int(fraction * 100 + 0.5), elapsed, eta);
    std::fflush(stderr);
    drawn_ = true;
}

void ProgressBar::done() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (drawn_ && tty_) std::fputc('\n', stderr);
    drawn_ = false;
    stage_.clear();
}

ValidatedMesh loadMeshOrThrow(const std::string& path, const GlobalOptions& g) {
    ValidatedMesh vm = loadControlMesh(path);
    if (!g.quiet)
        for (const auto& w : vm.warnings) std::cerr << "medialoop: warning: " << w << "\n";
    return vm;
}

void report(const GlobalOptions& g, const std::string& text, const nlohmann::json& summary) {
    if (g.json) std::cout << summary.dump(2) << "\n";
    else if (!g.quiet) std::cout << text;
}

std::string formatStatistics(const MeshStatistics& s) {
    std::ostringstream o;
    o << "vertices: " << s.vertices << "\nedges: " << s.edges << "\nfaces: " << s.faces << "\ngenus: " << s.genus
      << "\nextraordinary vertices: " << s.extraordinaryVertices << "\nvalence histogram:";
    for (auto [val, n] : s.valenceHistogram) o << " " << val << ":" << n;
    o << "\nbounding-box diameter D: " << s.diameter << "\n";
    return o.str();
}

nlohmann::json statisticsJson(const MeshStatistics& s) {
    nlohmann::json hist = nlohmann::json::object();
    for (auto [val, n] : s.valenceHistogram) hist[std::to_string(val)] = n;
    return {{"vertices", s.vertices}, {"edges", s.edges},          {"faces", s.faces},
            {"genus", s.genus},       {"extraordinary_vertices", s.extraordinaryVertices},
            {"valence_histogram", hist}, {"diameter", s.diameter}, {"volume", s.signedVolume}};
}

namespace {
// Valence -> the EVs of that valence, in vertex order.
std::map<int, std::vector<ExtraordinaryVertex>> evsByValence(const TriMesh& mesh) {
    std::map<int, std::vector<ExtraordinaryVertex>> by;
    for (const ExtraordinaryVertex& ev : extraordinaryVertices(mesh)) by[ev.eigen.valence].push_back(ev);
    return by;
}
}  // namespace

nlohmann::json extraordinaryJson(const TriMesh& mesh) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& [n, evs] : evsByValence(mesh)) {
        const LoopEigenstructure& e = evs.front().eigen;
        nlohmann::json ids = nlohmann::json::array();
        for (const auto& ev : evs) ids.push_back(ev.vertex);
        out.push_back({{"valence", n},
                       {"count", evs.size()},
                       {"lambda1", e.lambda1},
                       {"mu", e.mu},
                       {"nu", e.nu},
                       {"alpha", e.alpha},
                       {"curvature", e.boundedCurvature ? "bounded" : "unbounded"},
                       {"vertices", ids}});
    }
    return out;
}

std::string formatExtraordinary(const TriMesh& mesh) {
    std::ostringstream o;
    for (const auto& [n, evs] : evsByValence(mesh)) {
        const LoopEigenstructure& e = evs.front().eigen;
        char line[200];
        std::snprintf(line, sizeof line, "  valence %d: %zu EVs, lambda1 %.4f, mu %.4f, alpha %.3f, curvature %s (first: vertex %d)\n",
                      n, evs.size(), e.lambda1, e.mu, e.alpha, e.boundedCurvature ? "bounded" : "unbounded (singular)",
                      evs.front().vertex);
        o << line;
    }
    return o.str();
}

nlohmann::json controlMeshJson(const ValidatedMesh& vm) {
    nlohmann::json j = statisticsJson(vm.stats);
    j["extraordinary_by_valence"] = extraordinaryJson(vm.mesh);
    j["warnings"] = vm.warnings;  // includes a self-intersecting limit surface (Pipeline.h)
    return j;
}

}  // namespace medialoop::cli
