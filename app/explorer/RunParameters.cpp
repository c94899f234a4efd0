#include "RunParameters.h"

#include <tuple>

namespace explorer {

using namespace medialoop;

namespace {
auto runKey(const PipelineParams& p) {
    // eps, its criterion and delta only matter to the sampling and the rates.
    const bool usesEps = p.computeSampling || p.computeRates;
    return std::make_tuple(p.meshPath, p.level, p.singularRings, p.startLevel, p.tolExp, usesEps ? p.eps : 0.0,
                           usesEps ? int(p.criterion) : 0, usesEps ? p.delta : 0.0, p.approxLevelSmooth, int(p.evaluator), p.computeAxis, p.computeSampling,
                           p.computeRates, p.useCache, int(p.search), int(p.method), p.displayLevel,
                           p.lfsErrorTarget, p.nearFocalAccuracy, p.computeMedialMesh, p.medialMeshSpheres, p.medialMeshPruneAngle);
}
}  // namespace

bool sameRun(const PipelineParams& a, const PipelineParams& b) { return runKey(a) == runKey(b); }

void AutoRun::observe(const PipelineParams& edited, Clock::time_point now) {
    if (last_ && sameRun(*last_, edited)) return;
    last_ = std::make_unique<PipelineParams>(edited);
    changedAt_ = now;
}

bool AutoRun::pending(const PipelineParams& edited, const PipelineParams* requested) const {
    return enabled && (!requested || !sameRun(edited, *requested));
}

bool AutoRun::due(const PipelineParams& edited, const PipelineParams* requested, Clock::time_point now) const {
    if (!pending(edited, requested)) return false;
    if (!last_ || !sameRun(*last_, edited)) return false;  // observe() has not seen them yet
    return now - changedAt_ >= kDebounce;
}

}  // namespace explorer
