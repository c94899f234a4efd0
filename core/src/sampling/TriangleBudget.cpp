#include "medialoop/sampling/TriangleBudget.h"
#include "medialoop/base/Errors.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace medialoop {

// The count only grows as eps shrinks (roughly as eps^-2), so halve eps until the budget is
// exceeded, then bisect on log eps inside that bracket. Stepping down from eps = 1 keeps every
// probe within a small factor of TARGET; a first probe in the middle of [1e-3, 1] (eps ~ 0.03)
// would build hundreds of times the budget.
TriangleBudgetFit fitTriangleBudget(const LimitSurface& surface, const LfsOracle& lfs, long target,
                                    EpsSamplingOptions options, const ProgressCallback& progress,
                                    const CancelToken* cancel) {
    TriangleBudgetFit fit;
    auto sample = [&](double eps) {
        options.eps = eps;
        EpsSampling s = computeEpsSampling(surface, lfs, options, progress, cancel);
        fit.probes.emplace_back(eps, long(s.triangles.size()));
        return s;
    };
    fit.sampling = sample(1.0);
    if (long(fit.sampling.triangles.size()) > target)
        throw InputError("a budget of " + std::to_string(target) + " triangles is below the " +
                         std::to_string(fit.sampling.triangles.size()) + " triangles of eps = 1");
    fit.probes.clear();  // the probes list the search below eps = 1
    auto probe = [&](double logEps) -> bool {
        EpsSampling s = sample(std::exp(logEps));
        if (long(s.triangles.size()) > target) return false;
        fit.sampling = std::move(s);
        return true;
    };
    const double logFloor = std::log(1e-3);
    double hi = 0.0, lo = logFloor;  // hi satisfies the budget, lo does not (or is the floor)
    for (double x = std::log(0.5); x > logFloor; x += std::log(0.5)) {
        if (probe(x)) {
            hi = x;
        } else {
            lo = x;
            break;
        }
    }
    for (int it = 0; it < 10 && lo > logFloor; ++it) {
        const double mid = 0.5 * (lo + hi);
        if (probe(mid)) hi = mid;
        else lo = mid;
    }
    return fit;
}

int uniformLevelForTriangles(int controlFaces, long target) {
    return std::max(1, int(std::lround(std::sqrt(double(target) / controlFaces))));
}

}  // namespace medialoop
