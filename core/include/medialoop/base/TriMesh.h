#pragma once
// Plain indexed triangle mesh: the currency between pipeline stages.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

namespace medialoop {

using Vec3 = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;
using Tri = std::array<int, 3>;

struct TriMesh {
    std::vector<Vec3> points;
    std::vector<Tri> faces;
};

// Diameter of the axis-aligned bounding box: the unit all tolerances are relative to.
double boundingBoxDiameter(const std::vector<Vec3>& points);

// Number of faces incident to each vertex (on a closed manifold: its valence, the number of
// edges at it). Face indices must be in [0, points.size()).
std::vector<int> vertexValences(const TriMesh& mesh);

}  // namespace medialoop
