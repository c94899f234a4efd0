#pragma once
// Uniform tessellation of the limit surface (seed ch. 4.2.4): every patch tessellated with
// Bfr::Tessellation at rate l, stitched into one closed indexed mesh. Samples on shared
// control edges and at control vertices appear once.
#include "medialoop/surface/LimitSurface.h"

namespace medialoop {

struct SurfaceSample {
    int patch = 0;  // the patch that evaluated it (lowest-index face that contains it)
    double u = 0, v = 0;
    SurfacePoint geom;
};

struct Tessellation {
    int level = 1;
    int singularRings = 0;                 // > 0: graded toward singular EVs (SingularGrading.h)
    std::vector<SurfaceSample> vertices;
    std::vector<Tri> triangles;            // oriented like the control mesh (outward)
    std::vector<int> trianglePatch;        // patch each triangle lies on
    std::vector<std::vector<int>> patchVertexIds;  // per patch: local Bfr coord index -> global vertex
    std::vector<std::vector<Vec2>> patchUV;        // per patch: local coord index -> (u, v)

    TriMesh mesh() const;                  // positions + triangles
    std::vector<Vec3> normals() const;
};

// Canonical vertex order: the control vertices first (vertex i is control vertex i), then
// the interior samples of each control edge in order of (min, max) vertex, from the lower
// vertex up, then the interior samples of each face. The count is
// V + E(l-1) + F(l-1)(l-2)/2.
Tessellation tessellate(const LimitSurface& surface, int level, const ProgressCallback& progress = {},
                        const CancelToken* cancel = nullptr);

// That count for a closed triangle mesh with VERTICES vertices and FACES faces (E = 3F/2).
double uniformTessellationVertices(double vertices, double faces, int level);

// The one size guard of every uniform-level knob (foot points, display, emptiness check,
// evaluate's reference): refuses, before anything is allocated, a level whose tessellation of
// MESH would have more than LIMIT vertices (LIMIT <= 0: no limit), with the estimate:
// "OPTION L would need ~3.3e+06 NOUN on 400 faces (limit 2e+06)".
void checkTessellationSize(const std::string& option, const TriMesh& mesh, int level, double limit,
                           const std::string& noun = "points");

// Just the (u, v) points of a Bfr uniform tessellation of the triangle at rate LEVEL, and
// its triangles in local numbering: the building block for per-patch start values.
void tessellateDomain(int level, std::vector<Vec2>& uv, std::vector<Tri>& triangles);

}  // namespace medialoop
