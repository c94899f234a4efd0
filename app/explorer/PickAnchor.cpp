#include "PickAnchor.h"

#include <cmath>

namespace explorer {

using namespace medialoop;

PickAnchor anchorOf(const Tessellation& t, int v) {
    PickAnchor a;
    if (v < 0 || std::size_t(v) >= t.vertices.size()) return a;
    const SurfaceSample& s = t.vertices[std::size_t(v)];
    a.patch = s.patch;
    a.u = s.u;
    a.v = s.v;
    a.point = s.geom.p;
    return a;
}

int vertexAt(const Tessellation& t, const TessellationLocator& loc, const PickAnchor& a) {
    if (!a.valid() || t.vertices.empty()) return -1;
    // Same (patch, u, v): the same surface point exactly (the levels share grid points).
    if (std::size_t(a.patch) < t.patchUV.size() && std::size_t(a.patch) < t.patchVertexIds.size()) {
        const auto& uv = t.patchUV[std::size_t(a.patch)];
        for (std::size_t j = 0; j < uv.size(); ++j)
            if (std::abs(uv[j].x() - a.u) < 1e-12 && std::abs(uv[j].y() - a.v) < 1e-12)
                return t.patchVertexIds[std::size_t(a.patch)][j];
    }
    return loc.nearestVertex(a.point);
}

}  // namespace explorer
