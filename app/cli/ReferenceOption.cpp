#include "ReferenceOption.h"
#include "CliCommon.h"

#include "medialoop/base/AtomicFile.h"

#include "medialoop/base/Errors.h"
#include "medialoop/base/Parameters.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <optional>
#include <thread>
#include <cstdlib>
#include <sstream>

namespace medialoop::cli {
namespace {
double referenceSeconds() {
    if (const char* s = std::getenv("MEDIALOOP_REFERENCE_SECONDS"); s && *s) {
        char* end = nullptr;
        const double v = std::strtod(s, &end);
        if (end != s && v > 0 && v < 1e7) return v;
    }
    return 600;
}
}  // namespace

void addReferenceOption(CLI::App* sub, long& points) {
    sub->add_option("--reference-points", points,
                    "Limit points of the independent lfs reference (Loop refinement, exact masks, largest empty "
                    "balls; 0: skip)")
        ->check(CLI::Range(0L, 5000000L))
        ->capture_default_str();
}

nlohmann::json referenceCheckJson(const PipelineResult& r, long points, const std::vector<Vec3>& samples, double eps,
                                  double delta, std::string& text) {
    if (points <= 0) return nullptr;
    // A diagnostic with a time budget: near-spherical shapes make every nearest-point query at
    // a ball centre visit all points (quadratic), which must not hold the command for hours.
    CancelToken budget;
    std::atomic<bool> finished{false};
    std::thread watchdog([&] {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(referenceSeconds());
        while (!finished.load()) {
            if (interruptToken().cancelled() || std::chrono::steady_clock::now() > deadline) budget.cancel();
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
    });
    struct Join {
        std::atomic<bool>& f;
        std::thread& t;
        ~Join() { f.store(true), t.join(); }
    } join{finished, watchdog};
    ProgressBar bar(false);
    std::optional<ReferenceMedialAxis> built;
    std::optional<ReferenceCheck> checked;
    try {
        built.emplace(computeReferenceMedialAxis(r.mesh->mesh, points, bar.callback(), &budget));
        checked.emplace(checkAgainstReference(*built, samples, eps, delta, r.lfs.get(), &budget));
    } catch (const Cancelled&) {
        if (interruptToken().cancelled()) throw;
        const std::string why = "took more than " + formatNumber(referenceSeconds()) +
                                " s ($MEDIALOOP_REFERENCE_SECONDS); --reference-points 0 skips it";
        text += "independent lfs: skipped, " + why + "\n";
        return {{"skipped", why}};
    }
    const ReferenceMedialAxis& ref = *built;
    const ReferenceCheck& c = *checked;
    const double D = r.surface->diameter();
    char line[400];
    std::snprintf(line, sizeof line,
                  "independent lfs (%zu limit points, %d Loop steps): d(p,Q)/lfs_ref max %.4f, violations %ld of %ld "
                  "outside delta; computed lfs / lfs_ref max %.4f, q99 %.4f, %ld points > 1.1\n",
                  ref.surface.points.size(), c.refinements, c.ratioMax, c.violations, c.points, c.lfsRatioMax,
                  c.lfsRatioQ99, c.lfsOverTenPercent);
    text += line;
    if (const char* dump = std::getenv("MEDIALOOP_REFERENCE_CSV"); dump && *dump) {
        std::ostringstream csv;
        csv.precision(17);
        csv << "x,y,z,lfs_ref,ratio,lfs_over_lfs_ref,excluded\n";
        const auto& pts = ref.surface.points;
        for (std::size_t i = 0; i < pts.size(); ++i)
            csv << pts[i].x() << ',' << pts[i].y() << ',' << pts[i].z() << ',' << ref.lfs[i] << ',' << c.ratio[i] << ','
                << c.lfsRatio[i] << ',' << int(c.excluded[i]) << '\n';
        writeTextFile(dump, csv.str());
    }
    return {{"method", "Loop refinement + exact limit masks, largest empty tangent balls of the points, "
                       "lfs_ref = distance to the nearest ball centre (independent of the sphere search)"},
            {"limit_points", ref.surface.points.size()},
            {"loop_steps", c.refinements},
            {"points_checked", c.points},
            {"points_excluded_within_delta", c.excludedWithinDelta},
            {"ratio_max", c.ratioMax},
            {"violations", c.violations},
            {"worst_point", {c.worstPoint.x(), c.worstPoint.y(), c.worstPoint.z()}},
            {"lfs_over_lfs_ref_max", c.lfsRatioMax},
            {"lfs_over_lfs_ref_q99", c.lfsRatioQ99},
            {"lfs_over_1_1_lfs_ref", c.lfsOverTenPercent},
            {"diameter", D}};
}

}  // namespace medialoop::cli
