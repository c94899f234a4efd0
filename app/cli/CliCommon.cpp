#include "CliCommon.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <sstream>

namespace medialoop::cli {

ProgressBar::ProgressBar(bool enabled) : enabled_(enabled), tty_(isatty(STDERR_FILENO)) {}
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
        stage_ = stage;
        stageStart_ = now;
    }
    double elapsed = std::chrono::duration<double>(now - stageStart_).count();
    if (elapsed < 1.0) return;
    if (!tty_) {
        // Logs get one line per stage that is slow enough to be worth a bar.
        if (!drawn_) std::fprintf(stderr, "%s ...\n", stage.c_str());
        drawn_ = true;
        return;
    }
    const int width = 30;
    int filled = int(fraction * width + 0.5);
    std::fprintf(stderr, "\r%-16s [%.*s%*s] %3d%% %6.1fs", stage.c_str(), filled,
                 "##############################", width - filled, "", int(fraction * 100 + 0.5), elapsed);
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

}  // namespace medialoop::cli
