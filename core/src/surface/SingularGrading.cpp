#include "medialoop/surface/SingularGrading.h"
#include "medialoop/base/Errors.h"
#include "medialoop/base/Geometry.h"
#include "medialoop/mesh/ExtraordinaryVertices.h"

#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>

namespace medialoop {
namespace {

// A ring sample: on the foot edge from singular vertex EV toward vertex OTHER, ring J.
struct RingKey {
    int ev, other, ring;
    bool operator<(const RingKey& o) const {
        return std::tie(ev, other, ring) < std::tie(o.ev, o.other, o.ring);
    }
};

// Local coordinate index of global vertex ID in patch K (the patch's list is short: at most
// (l+1)(l+2)/2 + rings entries).
int localIndex(const Tessellation& t, int k, int id) {
    const auto& ids = t.patchVertexIds[std::size_t(k)];
    for (std::size_t j = 0; j < ids.size(); ++j)
        if (ids[j] == id) return int(j);
    throw std::logic_error("foot triangle vertex missing from its patch's coordinates");
}

}  // namespace

std::vector<int> singularVertices(const LimitSurface& surface) {
    std::vector<int> out;
    for (const ExtraordinaryVertex& ev : extraordinaryVertices(surface.controlMesh()))
        if (ev.singular()) out.push_back(ev.vertex);
    return out;
}

Tessellation gradeTowardSingularVertices(const LimitSurface& surface, Tessellation foot, int rings,
                                         const CancelToken* cancel) {
    if (rings < 0) throw InputError("number of singular rings must be >= 0, got " + std::to_string(rings));
    if (rings == 0 || foot.level < 2) return foot;
    const int V = int(surface.controlMesh().points.size());
    std::vector<char> singular(std::size_t(V), 0);
    bool any = false;
    for (int v : singularVertices(surface)) singular[std::size_t(v)] = 1, any = true;
    if (!any) return foot;

    // Foot vertices 0..V-1 are the control vertices (Tessellation.h's canonical order), so a
    // triangle is at a singular EV iff one of its ids is a singular control vertex.
    std::map<RingKey, int> ringVertex;
    std::vector<Tri> triangles;
    std::vector<int> trianglePatch;
    triangles.reserve(foot.triangles.size());
    trianglePatch.reserve(foot.triangles.size());
    for (std::size_t t = 0; t < foot.triangles.size(); ++t) {
        if (cancel && cancel->cancelled()) throw Cancelled();
        const Tri& tri = foot.triangles[t];
        const int k = foot.trianglePatch[t];
        int corner = -1;
        for (int i = 0; i < 3; ++i)
            if (tri[i] < V && singular[std::size_t(tri[i])]) corner = i;
        if (corner < 0) {
            triangles.push_back(tri);
            trianglePatch.push_back(k);
            continue;
        }
        // Rotate so that the EV comes first; the orientation (E, A, B) is kept.
        const int E = tri[corner], A = tri[(corner + 1) % 3], B = tri[(corner + 2) % 3];
        const Vec2 uvE = foot.patchUV[std::size_t(k)][std::size_t(localIndex(foot, k, E))];
        const Vec2 uvA = foot.patchUV[std::size_t(k)][std::size_t(localIndex(foot, k, A))];
        const Vec2 uvB = foot.patchUV[std::size_t(k)][std::size_t(localIndex(foot, k, B))];
        // Ring j at parameter fraction 2^-j of the edge from the EV; both triangles sharing
        // an edge at the EV find the same sample through its key.
        auto ringSample = [&](int other, const Vec2& uvOther, int j) {
            const Vec2 uv = uvE + std::ldexp(1.0, -j) * (uvOther - uvE);
            auto [it, inserted] = ringVertex.emplace(RingKey{E, other, j}, int(foot.vertices.size()));
            if (inserted) {
                SurfaceSample s;
                s.patch = k;
                s.u = uv.x();
                s.v = uv.y();
                s.geom = surface.evaluate(k, s.u, s.v);
                foot.vertices.push_back(s);
            }
            foot.patchVertexIds[std::size_t(k)].push_back(it->second);
            foot.patchUV[std::size_t(k)].push_back(uv);
            return it->second;
        };
        int outerA = A, outerB = B;
        for (int j = 1; j <= rings; ++j) {
            const int a = ringSample(A, uvA, j), b = ringSample(B, uvB, j);
            // The trapezoid (a, outerA, outerB, b) runs the same way round as (E, A, B).
            triangles.push_back({a, outerA, outerB});
            triangles.push_back({a, outerB, b});
            trianglePatch.push_back(k);
            trianglePatch.push_back(k);
            outerA = a;
            outerB = b;
        }
        triangles.push_back({E, outerA, outerB});
        trianglePatch.push_back(k);
    }
    foot.triangles = std::move(triangles);
    foot.trianglePatch = std::move(trianglePatch);

    foot.singularRings = rings;
    return foot;
}

}  // namespace medialoop
