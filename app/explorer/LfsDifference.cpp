#include "LfsDifference.h"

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
    if (a.params.evaluator == b->params.evaluator) {
        d.why = "both runs use the same evaluator";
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
    const bool aExact = a.params.evaluator == LimitSurface::Evaluator::Exact;
    const std::vector<double>& exact = aExact ? *a.displayLfs : *b->displayLfs;
    const std::vector<double>& bfr = aExact ? *b->displayLfs : *a.displayLfs;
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
