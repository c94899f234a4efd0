#include "medialoop/surface/GregoryFootprint.h"

#include <cmath>

namespace medialoop {
namespace {

Vec2 cornerUV(int c) { return c == 0 ? Vec2(0, 0) : (c == 1 ? Vec2(1, 0) : Vec2(0, 1)); }

// Barycentric coordinate of corner C at (u, v).
double barycentric(int c, double u, double v) { return c == 0 ? 1 - u - v : (c == 1 ? u : v); }

}  // namespace

Vec2 GregoryCap::innerEdgeStart() const {
    return (1 - size) * cornerUV(corner) + size * cornerUV((corner + 1) % 3);
}

Vec2 GregoryCap::innerEdgeEnd() const {
    return (1 - size) * cornerUV(corner) + size * cornerUV((corner + 2) % 3);
}

double gregoryCapSize(int approxLevel) { return std::ldexp(1.0, -approxLevel); }

std::vector<GregoryCap> gregoryFootprint(const LimitSurface& surface, int approxLevel) {
    std::vector<GregoryCap> caps;
    const double size = gregoryCapSize(approxLevel);
    for (int k = 0; k < surface.numPatches(); ++k) {
        const PatchInfo& info = surface.patch(k);
        for (int c = 0; c < 3; ++c)
            if (info.cornerExtraordinary[c]) caps.push_back({k, c, info.cornerVertex[c], size});
    }
    return caps;
}

bool inGregoryFootprint(const PatchInfo& patch, int approxLevel, double u, double v) {
    const double size = gregoryCapSize(approxLevel);
    for (int c = 0; c < 3; ++c)
        if (patch.cornerExtraordinary[c] && 1 - barycentric(c, u, v) <= size) return true;
    return false;
}

std::vector<std::vector<Vec3>> gregoryFootprintOutline(const LimitSurface& surface, int approxLevel, int samples) {
    std::vector<std::vector<Vec3>> lines;
    for (const GregoryCap& cap : gregoryFootprint(surface, approxLevel)) {
        const Vec2 a = cap.innerEdgeStart(), b = cap.innerEdgeEnd();
        std::vector<Vec3> line;
        line.reserve(std::size_t(samples) + 1);
        for (int i = 0; i <= samples; ++i) {
            const Vec2 uv = a + (double(i) / samples) * (b - a);
            line.push_back(surface.position(cap.patch, uv.x(), uv.y()));
        }
        lines.push_back(std::move(line));
    }
    return lines;
}

}  // namespace medialoop
