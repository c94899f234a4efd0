#include "medialoop/base/VertexNormals.h"

#include <cmath>

namespace medialoop {

std::vector<Vec3> angleWeightedNormals(const TriMesh& mesh) {
    std::vector<Vec3> n(mesh.points.size(), Vec3::Zero());
    for (const Tri& f : mesh.faces) {
        const Vec3 faceNormal = (mesh.points[std::size_t(f[1])] - mesh.points[std::size_t(f[0])])
                                    .cross(mesh.points[std::size_t(f[2])] - mesh.points[std::size_t(f[0])]);
        const double length = faceNormal.norm();
        if (!(length > 0)) continue;  // a degenerate face has no direction
        for (std::size_t c = 0; c < 3; ++c) {
            const Vec3& p = mesh.points[std::size_t(f[c])];
            const Vec3 a = mesh.points[std::size_t(f[(c + 1) % 3])] - p, b = mesh.points[std::size_t(f[(c + 2) % 3])] - p;
            const double angle = std::atan2(a.cross(b).norm(), a.dot(b));
            n[std::size_t(f[c])] += angle / length * faceNormal;
        }
    }
    for (Vec3& v : n)
        if (const double l = v.norm(); l > 0) v /= l;
    return n;
}

}  // namespace medialoop
