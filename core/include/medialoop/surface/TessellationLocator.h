#pragma once
// Spatial queries on a Tessellation: the first triangle a ray hits (with the hit's (u, v) on
// that triangle's patch) and the nearest tessellation vertex to a point. Built once from a
// copy of the tessellation's positions; const queries are thread-safe. CGAL's AABB tree and
// kd-tree do the work (private to the implementation).
#include "medialoop/surface/Tessellation.h"

#include <memory>
#include <optional>

namespace medialoop {

struct TessellationHit {
    Vec3 point = Vec3::Zero();  // on the flat triangle
    double t = 0;               // point = origin + t * direction
    int triangle = -1;          // index into Tessellation::triangles
    int patch = -1;             // Tessellation::trianglePatch[triangle]
    double u = 0, v = 0;        // the hit in that patch's (u, v) domain
};

class TessellationLocator {
public:
    explicit TessellationLocator(const Tessellation& t);
    ~TessellationLocator();
    TessellationLocator(const TessellationLocator&) = delete;
    TessellationLocator& operator=(const TessellationLocator&) = delete;

    // The hit nearest to ORIGIN along the ray ORIGIN + t DIRECTION, t >= 0 (DIRECTION need
    // not be unit); none if the ray misses every triangle. (u, v) interpolates the three
    // corners' coordinates in the triangle's own patch (a vertex on a shared edge or corner
    // was evaluated by another patch; its (u, v) in this patch comes from patchUV).
    std::optional<TessellationHit> raycast(const Vec3& origin, const Vec3& direction) const;

    // Index of the tessellation vertex nearest to P; -1 if there are no vertices.
    int nearestVertex(const Vec3& p) const;

    int numTriangles() const;
    int numVertices() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace medialoop
