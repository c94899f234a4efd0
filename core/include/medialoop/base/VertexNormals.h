#pragma once
// Vertex normals of a plain triangle mesh (one without limit-surface normals of its own).
#include "medialoop/base/TriMesh.h"

#include <vector>

namespace medialoop {

// Unit vertex normals of a triangle mesh, each the sum of its faces' unit normals weighted by
// the face's angle at the vertex (Thuermer & Wuethrich): independent of how a flat region is
// split into triangles, unlike area or uniform weights. Oriented like the faces; zero at a
// vertex without proper faces. For shading a mesh that has no surface normals of its own
// (an eps-sampling, a file) with the zebra or isophote stripes.
std::vector<Vec3> angleWeightedNormals(const TriMesh& mesh);

}  // namespace medialoop
