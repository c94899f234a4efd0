#include "PipelineOptions.h"
#include "UntrustedJson.h"
#include "medialoop/base/AtomicFile.h"
#include "medialoop/base/Errors.h"
#include "medialoop/medial/SphereStatistics.h"
#include "medialoop/sampling/EpsSizeEstimate.h"

#include <sys/resource.h>
#include <fcntl.h>
#include <unistd.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

namespace medialoop::cli {

void addPipelineOptions(CLI::App* sub, PipelineArgs& a, bool withEps) {
    PipelineParams& p = a.params;
    sub->add_option("mesh", p.meshPath, "Control mesh (.obj, .off, .ply, .stl)")->required();
    sub->add_option("-l,--level", p.level, "Foot-point tessellation level l")
        ->check(rangeOf(kFootLevel))
        ->capture_default_str();
    sub->add_option("--singular-rings", p.singularRings,
                    "Rings of extra foot points toward each singular extraordinary vertex (valence 3, >= 7), at "
                    "parameter distances 2^-1 ... 2^-N of the foot spacing; 0: uniform foot points")
        ->check(rangeOf(kSingularRings))
        ->capture_default_str();
    sub->add_option("--start-level", p.startLevel, "Newton start-value tessellation level l'")
        ->check(rangeOf(kStartLevel))
        ->capture_default_str();
    sub->add_option("-m,--tol-exp", p.tolExp, "Tolerance exponent m: tau_mesh = D 10^-m")
        ->check(rangeOf(kTolExp))
        ->capture_default_str();
    sub->add_option("--approx-level", p.approxLevelSmooth, "Bfr smooth approximation level (Gregory end-cap depth)")
        ->check(rangeOf(kApproxLevel))
        ->capture_default_str();
    sub->add_option("--search", a.search, "Radius search: shrinking (fast) or bisection (the seed's)")
        ->check(CLI::IsMember({"shrinking", "bisection"}))
        ->capture_default_str();
    addLfsAccuracyOptions(sub, p.lfsErrorTarget, p.nearFocalAccuracy);
    addEvaluatorOption(sub, a.evaluator);
    addMethodOption(sub, a.method);
    sub->add_flag("--no-cache", a.noCache, "Recompute the medial axis even if cached");
    sub->add_option("--cache-dir", p.cacheDir, "Medial-axis cache folder (default: ~/.cache/medialoop)");
    sub->add_option("-o,--out", a.outDir, "Output folder")->required();
    if (withEps) {
        sub->add_option("-e,--eps", p.eps, "eps in (0, 1]")->check(epsRange())->capture_default_str();
        sub->add_option("--delta", p.delta,
                        "Radius, in units of D, of the disks around singular extraordinary vertices (valence 3, >= 7) "
                        "where lfs -> 0 and the eps-condition is left unproven (0: 1000 tau_mesh)")
            ->check(finiteRange(0.0, 1.0))
            ->capture_default_str();
    }
    sub->add_flag("--force", a.force,
                  "Run even if the estimated size is above the limit (" + std::to_string(long(kEpsTriangleLimit)) +
                      " triangles or foot points, minutes each)");
}

void addCriterionOption(CLI::App* sub, PipelineArgs& a) { addCriterionOption(sub, a.criterion); }

std::string lfsNearZeroHint(const PipelineArgs& a) {
    // lfs near 0 along a curve: a baseline's medial axis that cuts the surface.
    const std::string which = a.params.method == MedialMethod::Smooth ? "" : " (--method " + a.method + ")";
    return "; a medial axis" + which + " that meets the surface does that; use --force to run anyway";
}

std::shared_ptr<const PipelineResult> runWithProgress(PipelineArgs& a, const GlobalOptions& g,
                                                      std::shared_ptr<const PipelineResult> previous) {
    a.params.useCache = !a.noCache;
    a.params.search = a.search == "bisection" ? RadiusSearch::Bisection : RadiusSearch::ShrinkingBall;
    a.params.evaluator = LimitSurface::parseEvaluator(a.evaluator);
    a.params.method = parseMedialMethod(a.method);
    a.params.criterion = parseEpsCriterion(a.criterion);
    if (a.force) a.params.epsSubTriangleLimit = 0;
    a.params.maxFootPoints = a.force ? 0 : long(kEpsTriangleLimit);
    ProgressBar bar(!g.quiet);
    const bool first = previous == nullptr;
    const auto earlierTimings = first ? std::vector<std::pair<std::string, double>>{} : previous->timings;
    std::shared_ptr<const PipelineResult> r = runPipeline(a.params, std::move(previous), bar.callback(), &interruptToken());
    if (r->cancelled) throw Interrupted();
    bar.done();
    if (r->epsLimitReached) throw InputError("--eps " + formatNumber(a.params.eps) + ": " + r->error + lfsNearZeroHint(a));
    if (r->sizeLimitReached) throw InputError(r->error + "; use --force to run anyway");
    if (!r->error.empty()) throw InputError(r->error);
    if (!first) {  // the summary's timings cover both runs
        auto all = std::make_shared<PipelineResult>(*r);
        all->timings.insert(all->timings.begin(), earlierTimings.begin(), earlierTimings.end());
        r = all;
    }
    if (!g.quiet && first)
        for (const auto& w : r->mesh->warnings) std::fprintf(stderr, "medialoop: warning: %s\n", w.c_str());
    return r;
}

void checkOutDir(const std::string& dir) {
    namespace fs = std::filesystem;
    if (dir.empty()) throw InputError("output folder is empty: give a path with --out");
    std::error_code ec;
    fs::path p = fs::absolute(dir, ec);
    if (fs::exists(p, ec) && !fs::is_directory(p, ec)) throw InputError("output folder is a file: " + dir);
    // The folder, or the nearest ancestor that exists, must be a writable directory.
    while (!fs::exists(p, ec) && p.has_parent_path() && p.parent_path() != p) p = p.parent_path();
    // Permission bits do not tell (root passes access() on /proc, a read-only mount has them
    // set): create and remove a probe file there.
    bool writable = false;
    if (fs::is_directory(p, ec)) {
        const fs::path probe = p / (".medialoop-probe-" + std::to_string(::getpid()));
        const int fd = ::open(probe.c_str(), O_CREAT | O_EXCL | O_WRONLY, 0600);
        if (fd >= 0) {
            writable = true;
            ::close(fd);
            fs::remove(probe, ec);
        }
    }
    if (!writable)
        throw InputError("cannot write output folder " + dir + ": " + p.string() + " is not a writable directory");
}

StagedOutputFolder stageOutDir(const std::string& dir) {
    checkInterrupted();
    checkOutDir(dir);
    return StagedOutputFolder(dir);
}

void prepareOutDir(const std::string& dir) {
    checkInterrupted();  // the last point at which an interrupt leaves no file behind
    checkOutDir(dir);
    std::error_code ec;
    if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec))
        throw InputError("output folder is a file: " + dir);
    std::filesystem::create_directories(dir, ec);
    if (ec) throw InputError("cannot create output folder " + dir + ": " + ec.message());
}

namespace {
std::string& commandName() {
    static std::string name;
    return name;
}

// The command recorded in the summary.json at PATH: "earlier" for a JSON summary that names none
// (an older version's), nullopt when the file is no JSON object at all (nothing worth keeping).
std::optional<std::string> summaryCommand(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec) || std::filesystem::file_size(path, ec) > (64u << 20)) return {};
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    try {
        const nlohmann::json j = parseUntrustedJson(text.str(), "summary.json");
        if (!j.is_object()) return {};
        if (j.contains("command") && j.at("command").is_string() && !j.at("command").get<std::string>().empty())
            return j.at("command").get<std::string>();
        return std::string("earlier");
    } catch (const std::exception&) {
    }
    return {};
}

// Another command's summary.json in the target folder, renamed out of the way of this one's.
void keepOtherCommandsSummary(const StagedOutputFolder& out) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path mine = out.path("summary.json"), theirs = fs::path(out.target()) / "summary.json";
    if (commandName().empty() || !fs::exists(mine, ec) || !fs::is_regular_file(theirs, ec)) return;
    const std::optional<std::string> recorded = summaryCommand(theirs);
    if (!recorded || *recorded == commandName()) return;
    std::string other = *recorded;
    for (char& c : other)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '-';
    fs::rename(theirs, fs::path(out.target()) / ("summary." + other + ".json"), ec);
}
}  // namespace

void setCommandName(const std::string& name) { commandName() = name; }

void writeSummary(const std::string& path, nlohmann::json summary) {
    if (!commandName().empty()) summary["command"] = commandName();
    writeTextFile(path, summary.dump(2) + "\n");
}

void publishOutDir(StagedOutputFolder& out) {
    checkInterrupted();  // the last point at which an interrupt leaves no file behind
    keepOtherCommandsSummary(out);
    out.publish();
}

nlohmann::json paramsJson(const PipelineParams& p) {
    return {{"mesh", p.meshPath},   {"level", p.level},   {"singular_rings", p.singularRings}, {"start_level", p.startLevel},
            {"tol_exp", p.tolExp},  {"eps", p.eps}, {"delta_over_D", p.delta},       {"approx_level_smooth", p.approxLevelSmooth},
            {"criterion", toString(p.criterion)},
            {"search", p.search == RadiusSearch::Bisection ? "bisection" : "shrinking"},
            {"evaluator", LimitSurface::toString(p.evaluator)}, {"method", toString(p.method)},
            {"near_focal_accuracy", p.nearFocalAccuracy}, {"lfs_error_target", p.lfsErrorTarget}};
}

nlohmann::json lfsErrorJson(const PipelineResult& r) {
    if (!r.lfsRefinement) {
        if (!(r.params.lfsErrorTarget > 0)) return nullptr;
        return {{"eta", nullptr},
                {"target", r.params.lfsErrorTarget},
                {"why_not_estimated", r.params.level < 2 ? "l = 1 has no coarser level inside it: lfs carries no margin"
                                                         : "a baseline method: lfs carries no margin"}};
    }
    const LfsRefinement& e = *r.lfsRefinement;
    long refined = 0;
    int finest = r.params.level;
    for (int l : e.patchLevel) refined += l > r.params.level, finest = std::max(finest, l);
    return {{"eta", e.eta},
            {"eta_uniform", e.etaBefore},
            {"margin", "lfs = distance to the soups / (1 + eta): every eps-test uses it"},
            {"estimate", "|lfs(l/P) - lfs(l)| / ((P^2 - 1) lfs(l)), P the smallest prime factor of l, at the foot points between the coarser ones, max per patch "
                         "(Richardson, second order); refined patches from their two finest levels; corner "
                         "sub-patches of singular EVs left out"},
            {"target", r.params.lfsErrorTarget},
            {"rounds", e.rounds},
            {"patches_refined", refined},
            {"finest_level", finest},
            {"added_foot_points", e.addedFootPoints},
            {"points_estimated", e.pointsEstimated}};
}

nlohmann::json timingsJson(const PipelineResult& r) {
    nlohmann::json t = nlohmann::json::object();
    for (const auto& [name, s] : r.timings) t[name] = s;
    return t;
}

// Status counts of the spheres in the corner sub-patches of the EVs, per valence ("6": away
// from every EV): where focal and singular spheres gather.
static nlohmann::json statusByValenceJson(const LimitSurface& surface, const Tessellation& foot,
                                          const std::vector<MedialSphere>& spheres) {
    const StatusByValence b = statusByCornerValence(surface, foot, spheres);
    auto counts = [](const StatusCounts& c) {
        nlohmann::json j = nlohmann::json::object();
        for (int k = 0; k < kSphereStatusCount; ++k)
            if (c[std::size_t(k)] > 0) j[toString(SphereStatus(k))] = c[std::size_t(k)];
        return j;
    };
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [valence, c] : b.nearEvOfValence) j[std::to_string(valence)] = counts(c);
    j["6"] = counts(b.awayFromEvs);
    return j;
}

nlohmann::json sphereStatsJson(const PipelineResult& r) {
    const MedialSpheres& s = *r.spheres;
    const MedialAxis& a = *r.axis;
    auto side = [&r](const std::vector<MedialSphere>& v, const MedialSoup& soup) {
        nlohmann::json st = nlohmann::json::object();
        long calls = 0, iters = 0;
        for (const auto& m : v) {
            st[toString(m.status)] = st.value(toString(m.status), 0) + 1;
            calls += m.closestPointCalls;
            iters += m.iterations;
        }
        return nlohmann::json{{"spheres", v.size()},
                              {"status", st},
                              {"triangles", soup.triangles.size()},
                              {"triangles_left_out_unbounded", soup.droppedTriangles},
                              {"closest_point_calls_per_sphere", v.empty() ? 0.0 : double(calls) / v.size()},
                              {"radius_steps_per_sphere", v.empty() ? 0.0 : double(iters) / v.size()},
                              {"status_by_corner_valence", statusByValenceJson(*r.surface, *r.foot, v)}};
    };
    return {{"tau_mesh", s.tauMesh}, {"inner", side(s.inner, a.inner)}, {"outer", side(s.outer, a.outer)}};
}

double peakMemoryMiB() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss / 1024.0;
}

}  // namespace medialoop::cli
