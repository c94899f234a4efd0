#include "LfsDifference.h"

#include "ComparisonSpec.h"
#include "RunParameters.h"

#include <algorithm>
#include <cmath>

namespace explorer {

using namespace medialoop;

namespace {

bool sameVertices(const Tessellation& a, const Tessellation& b) {
    if (a.level != b.level || a.vertices.size() != b.vertices.size()) return false;
    for (std::size_t i = 0; i < a.vertices.size(); ++i) {
        const SurfaceSample &x = a.vertices[i], &y = b.vertices[i];
        if (x.patch != y.patch || x.u != y.u || x.v != y.v) return false;
    }
    return true;
}

bool hasDisplayLfs(const PipelineResult& r) {
    return r.display && r.displayLfs && r.displayLfs->size() == r.display->vertices.size();
}

}  // namespace

LfsDifference lfsDifference(const PipelineResult& a, const PipelineResult* b) {
    LfsDifference d;
    if (!b) {
        d.why = "no comparison run yet";
        return d;
    }
    if (sameRun(a.params, b->params)) {
        d.why = "both runs have the same parameters";
        return d;
    }
    if (!hasDisplayLfs(a) || !hasDisplayLfs(*b)) {
        d.why = "display lfs not computed yet";
        return d;
    }
    if (!sameVertices(*a.display, *b->display)) {
        d.why = "the display tessellations differ";
        return d;
    }
    // Only the evaluator differs: exact - Bfr in either order.
    PipelineParams onlyEvaluator = a.params;
    onlyEvaluator.evaluator = b->params.evaluator;
    const bool evaluators = sameRun(onlyEvaluator, b->params);
    const bool swap = evaluators && a.params.evaluator != LimitSurface::Evaluator::Exact;
    const std::vector<double>& exact = swap ? *b->displayLfs : *a.displayLfs;  // the minuend
    const std::vector<double>& bfr = swap ? *a.displayLfs : *b->displayLfs;
    if (evaluators) d.minuend = "exact", d.subtrahend = "Bfr";
    d.differ = describeDifference(swap ? b->params : a.params, swap ? a.params : b->params);
    const double D = a.mesh ? a.mesh->stats.diameter : 1.0;
    const double roundOff = 1e-12;
    d.perVertex.resize(exact.size());
    for (std::size_t i = 0; i < exact.size(); ++i) {
        double x = (exact[i] - bfr[i]) / D;
        if (!std::isfinite(x)) x = 0;
        d.perVertex[i] = float(x);
        d.maxAbs = std::max(d.maxAbs, float(std::abs(x)));
        if (x > roundOff) ++d.positive;
        if (x < -roundOff) ++d.negative;
    }
    return d;
}

}  // namespace explorer
