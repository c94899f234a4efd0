#include "medialoop/surface/RateTessellation.h"
#include "medialoop/base/Errors.h"
#include "medialoop/base/Geometry.h"

#include <opensubdiv/bfr/parameterization.h>
#include <opensubdiv/bfr/tessellation.h>

#include <tbb/parallel_for.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace medialoop {

int PatchTessellationRates::edgeRate(const TriMesh& control, int k, int j) const {
    const Tri& f = control.faces[k];
    auto it = edge.find(edgeKey(f[j], f[(j + 1) % 3]));
    if (it == edge.end()) throw InputError("no tessellation rate for control edge " + std::to_string(f[j]) + "-" +
                                           std::to_string(f[(j + 1) % 3]));
    return it->second;
}

void tessellateDomainWithRates(const std::array<int, 4>& rates, std::vector<Vec2>& uv, std::vector<Tri>& triangles) {
    using namespace OpenSubdiv;
    for (int r : rates)
        if (r < 1 || r > kMaxTessellationRate)
            throw InputError("tessellation rate " + std::to_string(r) + " outside [1, " +
                             std::to_string(kMaxTessellationRate) + "]");
    Bfr::Parameterization param(Sdc::SCHEME_LOOP, 3);
    Bfr::Tessellation::Options topts;
    topts.SetFacetSize(3);
    // Three edge rates and an explicit inner rate (Bfr: N + 1 rates).
    Bfr::Tessellation tess(param, 4, rates.data(), topts);
    if (!tess.IsValid()) throw std::logic_error("Bfr::Tessellation rejected the rates");
    std::vector<double> coords(2 * tess.GetNumCoords());
    tess.GetCoords(coords.data());
    uv.resize(tess.GetNumCoords());
    for (int i = 0; i < tess.GetNumCoords(); ++i) uv[i] = Vec2(coords[2 * i], coords[2 * i + 1]);
    std::vector<int> facets(3 * tess.GetNumFacets());
    tess.GetFacets(facets.data());
    triangles.resize(tess.GetNumFacets());
    for (int i = 0; i < tess.GetNumFacets(); ++i) triangles[i] = {facets[3 * i], facets[3 * i + 1], facets[3 * i + 2]};
}

Tessellation tessellateWithRates(const LimitSurface& surface, const PatchTessellationRates& rates,
                                 const ProgressCallback& progress, const CancelToken* cancel) {
    const TriMesh& ctrl = surface.controlMesh();
    const int K = surface.numPatches();
    const int V = int(ctrl.points.size());
    if (int(rates.inner.size()) != K) throw InputError("tessellation rates: one inner rate per patch expected");

    // Each control edge's interior points get a contiguous block of ids, in edge-key order.
    std::map<std::uint64_t, std::pair<int, int>> edgeBlock;  // key -> (first id, rate)
    int next = V;
    for (const Tri& f : ctrl.faces)
        for (int j = 0; j < 3; ++j) edgeBlock.emplace(edgeKey(f[j], f[(j + 1) % 3]), std::pair<int, int>{0, 0});
    for (auto& [key, block] : edgeBlock) {
        auto it = rates.edge.find(key);
        if (it == rates.edge.end()) throw InputError("tessellation rates: a control edge has no rate");
        block = {next, it->second};
        next += it->second - 1;
    }

    std::vector<std::vector<Vec2>> uv(K);
    std::vector<std::vector<Tri>> local(K);
    tbb::parallel_for(0, K, [&](int k) {
        tessellateDomainWithRates({rates.edgeRate(ctrl, k, 0), rates.edgeRate(ctrl, k, 1), rates.edgeRate(ctrl, k, 2),
                                   rates.inner[k]},
                                  uv[k], local[k]);
    });

    // Owner of each shared point: the lowest patch index that contains it (as in tessellate).
    std::vector<int> ownerOfVertex(V, K);
    std::map<std::uint64_t, int> ownerOfEdge;
    for (int k = 0; k < K; ++k)
        for (int j = 0; j < 3; ++j) {
            const Tri& f = ctrl.faces[k];
            ownerOfVertex[f[j]] = std::min(ownerOfVertex[f[j]], k);
            auto [it, inserted] = ownerOfEdge.emplace(edgeKey(f[j], f[(j + 1) % 3]), k);
            if (!inserted) it->second = std::min(it->second, k);
        }

    Tessellation t;
    t.level = 0;  // not uniform
    t.patchVertexIds.assign(K, {});
    t.patchUV = uv;
    std::vector<std::vector<char>> owns(K);
    for (int k = 0; k < K; ++k) {
        const Tri& f = ctrl.faces[k];
        auto& ids = t.patchVertexIds[k];
        ids.resize(uv[k].size());
        owns[k].assign(uv[k].size(), 0);
        for (std::size_t i = 0; i < uv[k].size(); ++i) {
            const double u = uv[k][i].x(), v = uv[k][i].y(), w = 1.0 - u - v;
            const bool onE0 = std::abs(v) < 1e-12, onE1 = std::abs(w) < 1e-12, onE2 = std::abs(u) < 1e-12;
            int id = -1;
            bool own = false;
            if (onE0 && onE2) id = f[0];
            else if (onE0 && onE1) id = f[1];
            else if (onE1 && onE2) id = f[2];
            if (id >= 0) {
                own = ownerOfVertex[id] == k;
            } else if (onE0 || onE1 || onE2) {
                // Edge j runs from corner j to corner j+1; Bfr spaces its points uniformly.
                const int j = onE0 ? 0 : (onE1 ? 1 : 2);
                const double frac = j == 0 ? u : (j == 1 ? v : 1.0 - v);
                const int a = f[j], b = f[(j + 1) % 3];
                const std::uint64_t key = edgeKey(a, b);
                const auto [first, rate] = edgeBlock.at(key);
                int step = int(std::lround(frac * rate));
                if (std::abs(frac * rate - step) > 1e-6 || step < 1 || step >= rate)
                    throw std::logic_error("rate tessellation: edge point off its grid");
                if (a > b) step = rate - step;  // count from the lower vertex
                id = first + step - 1;
                own = ownerOfEdge.at(key) == k;
            } else {
                id = next++;
                own = true;
            }
            ids[i] = id;
            owns[k][i] = own;
        }
        for (const Tri& lt : local[k]) {
            t.triangles.push_back({ids[lt[0]], ids[lt[1]], ids[lt[2]]});
            t.trianglePatch.push_back(k);
        }
    }
    t.vertices.assign(next, SurfaceSample{});

    StageProgress stage("rate tessellation", K, progress, cancel);
    tbb::parallel_for(0, K, [&](int k) {
        for (std::size_t i = 0; i < uv[k].size(); ++i) {
            if (!owns[k][i]) continue;
            SurfaceSample& s = t.vertices[t.patchVertexIds[k][i]];
            s.patch = k;
            s.u = uv[k][i].x();
            s.v = uv[k][i].y();
            s.geom = surface.evaluate(k, s.u, s.v);
        }
        stage.step();
    });
    stage.finish();
    return t;
}

}  // namespace medialoop
