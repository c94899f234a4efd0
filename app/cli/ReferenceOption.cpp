#include "ReferenceOption.h"
#include "CliCommon.h"

#include "medialoop/base/AtomicFile.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace medialoop::cli {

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
    ProgressBar bar(false);
    const ReferenceMedialAxis ref = computeReferenceMedialAxis(r.mesh->mesh, points, bar.callback(), &interruptToken());
    const ReferenceCheck c = checkAgainstReference(ref, samples, eps, delta, r.lfs.get(), &interruptToken());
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
