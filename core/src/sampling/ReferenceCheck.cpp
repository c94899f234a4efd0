#include "medialoop/sampling/ReferenceCheck.h"
#include "medialoop/base/Errors.h"
#include "medialoop/mesh/ExtraordinaryVertices.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace medialoop {

ReferenceCheck checkAgainstReference(const ReferenceMedialAxis& ref, const std::vector<Vec3>& samples, double eps,
                                     double delta, const LfsOracle* computed, const CancelToken* cancel) {
    ReferenceCheck c;
    c.refinements = ref.surface.refinements;
    const std::vector<Vec3>& pts = ref.surface.points;
    const std::size_t n = pts.size();
    // Loop refinement keeps the control vertices' indices, so the EVs are those of the refined mesh.
    std::vector<Vec3> singular;
    for (const ExtraordinaryVertex& ev : extraordinaryVertices(ref.surface.refined))
        if (ev.singular()) singular.push_back(pts[ev.vertex]);
    std::vector<char>& excluded = c.excluded;
    excluded.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i)
        for (const Vec3& s : singular)
            if ((pts[i] - s).norm() < delta) excluded[i] = 1;
    const PointSetBalls q(samples);
    std::vector<double>& ratio = c.ratio;
    std::vector<double>& lfsRatio = c.lfsRatio;
    ratio.assign(n, 0);
    lfsRatio.assign(n, 0);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1024), [&](const tbb::blocked_range<std::size_t>& r) {
        if (cancel && cancel->cancelled()) return;
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
            if (cancel && cancel->cancelled()) return;
            if (excluded[i]) continue;
            if (!samples.empty()) ratio[i] = q.nearestDistance(pts[i]) / ref.lfs[i];
            if (computed) lfsRatio[i] = computed->lfs(pts[i]) / ref.lfs[i];
        }
    });
    if (cancel && cancel->cancelled()) throw Cancelled();
    std::vector<double> sorted;
    for (std::size_t i = 0; i < n; ++i) {
        if (excluded[i]) {
            ++c.excludedWithinDelta;
            continue;
        }
        ++c.points;
        if (!(ratio[i] < eps) && !samples.empty()) ++c.violations;
        if (ratio[i] > c.ratioMax) c.ratioMax = ratio[i], c.worstPoint = pts[i];
        if (computed) {
            c.lfsRatioMax = std::max(c.lfsRatioMax, lfsRatio[i]);
            c.lfsOverTenPercent += lfsRatio[i] > 1.1;
            sorted.push_back(lfsRatio[i]);
        }
    }
    if (!sorted.empty()) {
        const std::size_t k = std::min(sorted.size() - 1, std::size_t(0.99 * double(sorted.size() - 1) + 0.5));
        std::nth_element(sorted.begin(), sorted.begin() + long(k), sorted.end());
        c.lfsRatioQ99 = sorted[k];
    }
    return c;
}

}  // namespace medialoop
