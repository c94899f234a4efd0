#pragma once
// Small geometric helpers every layer shares: undirected edge keys, the tolerance
// tau = D 10^-m, and the parameter triangle T = {u, v >= 0, u + v <= 1} of every patch.
#include "medialoop/base/TriMesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace medialoop {

// Key of the undirected edge {a, b}: the same for (a, b) and (b, a).
inline std::uint64_t edgeKey(int a, int b) {
    if (a > b) std::swap(a, b);
    return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

// tau_mesh = D 10^-m (seed ch. 4.3): every tolerance is relative to the diameter D.
inline double tauMesh(double diameter, int tolExp) { return diameter * std::pow(10.0, -tolExp); }

// UV moved at least MARGIN inside T (off both legs and the hypotenuse), so that a Newton
// step from it has room in every direction.
inline Vec2 nudgeIntoTriangle(Vec2 uv, double margin) {
    uv.x() = std::max(uv.x(), margin);
    uv.y() = std::max(uv.y(), margin);
    if (uv.x() + uv.y() > 1 - margin) uv *= (1 - margin) / (uv.x() + uv.y());
    return uv;
}

inline bool insideTriangle(const Vec2& uv) { return uv.x() >= 0 && uv.y() >= 0 && uv.x() + uv.y() <= 1; }

}  // namespace medialoop
