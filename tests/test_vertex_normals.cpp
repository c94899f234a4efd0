// Angle-weighted vertex normals (base/VertexNormals.h), for shading meshes without surface normals.
#include "medialoop/base/VertexNormals.h"
#include "medialoop/mesh/ShapeGenerators.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace medialoop;

// A box's corner is shared by three faces at right angles: whatever the triangulation of the
// faces, the angle weights (pi/2 per face) give the diagonal; area or count weights would
// lean toward the face split into more triangles at that corner.
TEST(AngleWeightedNormals, BoxCornersPointAlongTheDiagonal) {
    const TriMesh box = makeCuboid(2, 1, 1);
    const std::vector<Vec3> n = angleWeightedNormals(box);
    ASSERT_EQ(n.size(), box.points.size());
    for (std::size_t i = 0; i < box.points.size(); ++i) {
        const Vec3& p = box.points[i];
        const Vec3 diagonal = Vec3(p.x() > 0 ? 1 : -1, p.y() > 0 ? 1 : -1, p.z() > 0 ? 1 : -1).normalized();
        EXPECT_NEAR((n[i] - diagonal).norm(), 0.0, 1e-12) << "corner " << i;
    }
}

// On an icosphere the normal is radial up to the facets' deviation, and outward like the faces.
TEST(AngleWeightedNormals, IcosphereNormalsAreRadialAndOutward) {
    const TriMesh ico = makeIcosphere(3);
    const std::vector<Vec3> n = angleWeightedNormals(ico);
    for (std::size_t i = 0; i < ico.points.size(); ++i) {
        EXPECT_NEAR(n[i].norm(), 1.0, 1e-12);
        EXPECT_GT(n[i].dot(ico.points[i].normalized()), 0.9995) << i;
    }
    // Reversed faces: reversed normals.
    TriMesh flipped = ico;
    for (Tri& f : flipped.faces) std::swap(f[1], f[2]);
    const std::vector<Vec3> m = angleWeightedNormals(flipped);
    for (std::size_t i = 0; i < n.size(); ++i) EXPECT_NEAR((m[i] + n[i]).norm(), 0.0, 1e-12);
}

// A degenerate face adds nothing; an isolated vertex keeps a zero normal.
TEST(AngleWeightedNormals, DegenerateFacesAndIsolatedVertices) {
    TriMesh m;
    m.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(2, 0, 0), Vec3(5, 5, 5)};
    m.faces = {{0, 1, 2}, {0, 1, 3}};  // the second is collinear
    const std::vector<Vec3> n = angleWeightedNormals(m);
    EXPECT_NEAR((n[0] - Vec3::UnitZ()).norm(), 0.0, 1e-12);
    EXPECT_EQ(n[3], Vec3::Zero());
    EXPECT_EQ(n[4], Vec3::Zero());
}
