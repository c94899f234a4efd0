#include "medialoop/surface/Tessellation.h"
#include "medialoop/base/Parameters.h"
#include "medialoop/base/Geometry.h"
#include "medialoop/base/Errors.h"

#include <cstdio>
#include <opensubdiv/bfr/parameterization.h>
#include <opensubdiv/bfr/tessellation.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace medialoop {
namespace {
using namespace OpenSubdiv;


}  // namespace

void tessellateDomain(int level, std::vector<Vec2>& uv, std::vector<Tri>& triangles) {
    Bfr::Parameterization param(Sdc::SCHEME_LOOP, 3);
    Bfr::Tessellation::Options topts;
    topts.SetFacetSize(3);
    Bfr::Tessellation tess(param, level, topts);
    std::vector<double> coords(2 * tess.GetNumCoords());
    tess.GetCoords(coords.data());
    uv.resize(tess.GetNumCoords());
    for (int i = 0; i < tess.GetNumCoords(); ++i) uv[i] = Vec2(coords[2 * i], coords[2 * i + 1]);
    std::vector<int> facets(3 * tess.GetNumFacets());
    tess.GetFacets(facets.data());
    triangles.resize(tess.GetNumFacets());
    for (int i = 0; i < tess.GetNumFacets(); ++i) triangles[i] = {facets[3 * i], facets[3 * i + 1], facets[3 * i + 2]};
}

TriMesh Tessellation::mesh() const {
    TriMesh m;
    m.points.reserve(vertices.size());
    for (const auto& s : vertices) m.points.push_back(s.geom.p);
    m.faces = triangles;
    return m;
}

std::vector<Vec3> Tessellation::normals() const {
    std::vector<Vec3> n;
    n.reserve(vertices.size());
    for (const auto& s : vertices) n.push_back(s.geom.normal());
    return n;
}

double uniformTessellationVertices(double vertices, double faces, int level) {
    const double l = level, E = 1.5 * faces;
    return vertices + E * (l - 1) + faces * (l - 1) * (l - 2) / 2;
}

void checkTessellationSize(const std::string& option, const TriMesh& mesh, int level, double limit, const std::string& noun) {
    const double count = uniformTessellationVertices(double(mesh.points.size()), double(mesh.faces.size()), level);
    if (!(limit > 0) || count <= limit) return;
    char estimate[32], rest[96];
    std::snprintf(estimate, sizeof estimate, " %d would need ~%.2g ", level, count);
    std::snprintf(rest, sizeof rest, " on %zu faces (limit %.2g)", mesh.faces.size(), limit);
    throw InputError(option + estimate + noun + rest);
}

Tessellation tessellate(const LimitSurface& surface, int level, const ProgressCallback& progress,
                        const CancelToken* cancel) {
    checkRange(kTessellationLevel, level);
    const TriMesh& ctrl = surface.controlMesh();
    const int K = surface.numPatches();
    const int V = int(ctrl.points.size());

    // Canonical edge numbering by (min, max) vertex.
    std::map<std::uint64_t, int> edgeIndex;
    for (const Tri& f : ctrl.faces)
        for (int i = 0; i < 3; ++i) edgeIndex.emplace(edgeKey(f[i], f[(i + 1) % 3]), 0);
    {
        int e = 0;
        for (auto& kv : edgeIndex) kv.second = e++;
    }
    const int E = int(edgeIndex.size());
    const int perEdge = level - 1;
    const int perFace = (level - 1) * (level - 2) / 2;
    const int edgeBase = V, faceBase = V + E * perEdge;
    const int total = faceBase + K * perFace;

    std::vector<Vec2> uv;
    std::vector<Tri> localTris;
    tessellateDomain(level, uv, localTris);

    Tessellation t;
    t.level = level;
    t.vertices.assign(total, SurfaceSample{});
    t.patchVertexIds.assign(K, {});
    t.patchUV.assign(K, uv);
    t.triangles.reserve(std::size_t(K) * localTris.size());
    t.trianglePatch.reserve(std::size_t(K) * localTris.size());

    // Owner of each shared sample: the lowest patch index that contains it.
    std::vector<int> ownerOfVertex(V, K), ownerOfEdge(E, K);
    for (int k = 0; k < K; ++k)
        for (int i = 0; i < 3; ++i) {
            const Tri& f = ctrl.faces[k];
            ownerOfVertex[f[i]] = std::min(ownerOfVertex[f[i]], k);
            int& eo = ownerOfEdge[edgeIndex.at(edgeKey(f[i], f[(i + 1) % 3]))];
            eo = std::min(eo, k);
        }

    // Local coord -> global id, and whether this patch owns (evaluates) it.
    std::vector<std::vector<char>> owns(K);
    const double tol = 0.25 / level;
    for (int k = 0; k < K; ++k) {
        const Tri& f = ctrl.faces[k];
        auto& ids = t.patchVertexIds[k];
        ids.resize(uv.size());
        owns[k].assign(uv.size(), 0);
        int interiorLocal = 0;
        for (std::size_t i = 0; i < uv.size(); ++i) {
            const double u = uv[i].x(), v = uv[i].y(), w = 1.0 - u - v;
            // Which corners is this point at, or on which edge of T does it lie?
            const bool onE0 = std::abs(v) < 1e-12, onE1 = std::abs(w) < 1e-12, onE2 = std::abs(u) < 1e-12;
            int id = -1;
            bool own = false;
            if (onE0 && onE2) id = f[0];
            else if (onE0 && onE1) id = f[1];
            else if (onE1 && onE2) id = f[2];
            if (id >= 0) {
                own = ownerOfVertex[id] == k;
            } else if (onE0 || onE1 || onE2) {
                // Edge j runs from corner j to corner j+1; t is the fraction along it.
                int j = onE0 ? 0 : (onE1 ? 1 : 2);
                double frac = j == 0 ? u : (j == 1 ? v : 1.0 - v);
                int a = f[j], b = f[(j + 1) % 3];
                int step = int(std::lround(frac * level));
                if (std::abs(frac * level - step) > tol * level) throw std::logic_error("tessellation coord off grid");
                if (a > b) step = level - step;  // count from the lower vertex
                int e = edgeIndex.at(edgeKey(a, b));
                id = edgeBase + e * perEdge + (step - 1);
                own = ownerOfEdge[e] == k;
            } else {
                id = faceBase + k * perFace + interiorLocal++;
                own = true;
            }
            ids[i] = id;
            owns[k][i] = own;
        }
        if (interiorLocal != perFace) throw std::logic_error("unexpected interior count in Bfr tessellation");
        for (const Tri& lt : localTris) {
            t.triangles.push_back({ids[lt[0]], ids[lt[1]], ids[lt[2]]});
            t.trianglePatch.push_back(k);
        }
    }

    StageProgress stage("tessellation", K, progress, cancel);
    tbb::parallel_for(0, K, [&](int k) {
        for (std::size_t i = 0; i < uv.size(); ++i) {
            if (!owns[k][i]) continue;
            SurfaceSample& s = t.vertices[t.patchVertexIds[k][i]];
            s.patch = k;
            s.u = uv[i].x();
            s.v = uv[i].y();
            s.geom = surface.evaluate(k, s.u, s.v);
        }
        stage.step();
    });
    stage.finish();
    return t;
}

}  // namespace medialoop
