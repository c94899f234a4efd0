#pragma once
// Cross-sections by a plane, for the explorer's slice view (the MA of a 2D section read like
// a textbook figure): an indexed triangle set (the limit surface's tessellation, an MA soup)
// cut into polylines, and a sphere cut into a circle.
#include "medialoop/base/TriMesh.h"

#include <optional>
#include <vector>

namespace medialoop {

// The points x with dot(normal, x) = offset; NORMAL has unit length.
struct Plane {
    Vec3 normal = Vec3::UnitZ();
    double offset = 0;
    double distance(const Vec3& p) const { return normal.dot(p) - offset; }
};

struct SectionPolyline {
    std::vector<Vec3> points;
    bool closed = false;  // the last point joins the first (which is not repeated)
};

struct PlaneSection {
    std::vector<SectionPolyline> polylines;
    std::size_t segments = 0;  // one per cut triangle
};

// The section of the triangles by PLANE: one segment per triangle with vertices on both
// sides, chained into polylines through the edges the segments share (indices, not
// positions), so a closed manifold mesh gives closed curves and a soup gives open chains
// where it has boundary or non-manifold edges (a chain stops at an edge of more than two
// cut triangles). A vertex on the plane counts as being on the positive side (simulation of
// simplicity): no triangle yields a point or three-point cut and the chaining stays exact.
PlaneSection sectionTriangles(const std::vector<Vec3>& points, const std::vector<Tri>& triangles, const Plane& plane);

struct SectionCircle {
    Vec3 centre = Vec3::Zero();  // on the plane
    double radius = 0;
};

// Sphere B(CENTRE, RADIUS) cut by PLANE: the circle of radius sqrt(R^2 - d^2) around the
// centre's projection, none when |d| >= R.
std::optional<SectionCircle> sectionSphere(const Vec3& centre, double radius, const Plane& plane);

// Orthonormal axes (u, v) of PLANE with u x v = normal, so that a figure drawn with u to the
// right and v up is the section seen from the normal's side; v is the world z axis (the
// explorer's up) projected into the plane, or the y axis when the plane is horizontal.
void planeAxes(const Plane& plane, Vec3& u, Vec3& v);

}  // namespace medialoop
