#include "CurvatureMap.h"

#include <algorithm>
#include <cmath>

namespace explorer {

const char* curvatureLabel(CurvatureKind k) {
    switch (k) {
        case CurvatureKind::Gaussian: return "Gaussian curvature K D^2";
        case CurvatureKind::Mean: return "mean curvature H D";
        case CurvatureKind::Min: return "min principal curvature k1 D";
        case CurvatureKind::Max: return "max principal curvature k2 D";
    }
    return "";
}

CurvatureField curvatureField(const std::vector<medialoop::SurfaceCurvature>& c, CurvatureKind kind, double diameter) {
    CurvatureField f;
    f.perVertex.resize(c.size(), 0.0f);
    f.valid.resize(c.size(), false);
    const double D = diameter > 0 ? diameter : 1.0;
    std::vector<float> mags;
    mags.reserve(c.size());
    for (std::size_t i = 0; i < c.size(); ++i) {
        if (!c[i].valid) {
            ++f.undefined;
            continue;
        }
        const double x = kind == CurvatureKind::Gaussian ? c[i].gaussian * D * D
                         : kind == CurvatureKind::Mean   ? c[i].mean * D
                         : kind == CurvatureKind::Min    ? c[i].kMin * D
                                                         : c[i].kMax * D;
        f.perVertex[i] = float(x);
        f.valid[i] = true;
        if (x > 0) ++f.positive;
        if (x < 0) ++f.negative;
        mags.push_back(float(std::abs(x)));
        f.maxAbs = std::max(f.maxAbs, float(std::abs(x)));
    }
    if (!mags.empty()) {
        const std::size_t k = std::min(mags.size() - 1, std::size_t(0.95 * double(mags.size())));
        std::nth_element(mags.begin(), mags.begin() + std::ptrdiff_t(k), mags.end());
        f.range = mags[k];
    }
    if (!(f.range > 0)) f.range = f.maxAbs > 0 ? f.maxAbs : 1.0f;
    return f;
}

float curvatureFraction(float x, float range, bool log) {
    if (!(range > 0)) return 0.0f;
    if (!log) return std::clamp(x / range, -1.0f, 1.0f);
    // sign(x) log10(1 + |x| / c) / log10(1 + range / c), c = range 10^-decades
    const float c = range * std::pow(10.0f, -kLogDecades);
    const float t = std::log10(1.0f + std::abs(x) / c) / std::log10(1.0f + range / c);
    return std::clamp(std::copysign(t, x), -1.0f, 1.0f);
}

float curvatureAtFraction(float t, float range, bool log) {
    if (!log) return t * range;
    const float c = range * std::pow(10.0f, -kLogDecades);
    const float m = c * (std::pow(1.0f + range / c, std::abs(t)) - 1.0f);
    return std::copysign(m, t);
}

}  // namespace explorer
