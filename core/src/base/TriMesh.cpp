#include "medialoop/base/TriMesh.h"
#include <limits>

namespace medialoop {

double boundingBoxDiameter(const std::vector<Vec3>& points) {
    if (points.empty()) return 0.0;
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
    Vec3 hi = -lo;
    for (const Vec3& p : points) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    return (hi - lo).norm();
}

std::vector<int> vertexValences(const TriMesh& mesh) {
    std::vector<int> valence(mesh.points.size(), 0);
    for (const Tri& f : mesh.faces)
        for (int v : f) ++valence[std::size_t(v)];
    return valence;
}

}  // namespace medialoop
