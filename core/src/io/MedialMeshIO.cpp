#include "medialoop/io/MedialMeshIO.h"
#include "medialoop/base/AtomicFile.h"
#include "medialoop/base/NumberText.h"

#include <algorithm>
#include <set>

namespace medialoop {
namespace {
std::vector<std::array<int, 2>> edgesInNoTriangle(const MedialMesh& mesh) {
    std::set<std::array<int, 2>> inTriangle;
    for (const Tri& t : mesh.triangles)
        for (int i = 0; i < 3; ++i) inTriangle.insert({std::min(t[i], t[(i + 1) % 3]), std::max(t[i], t[(i + 1) % 3])});
    std::vector<std::array<int, 2>> lone;
    for (const auto& e : mesh.edges)
        if (!inTriangle.count(e)) lone.push_back(e);
    return lone;
}
}  // namespace

void writeMedialMeshMa(const std::string& path, const MedialMesh& mesh) {
    NumberText o;
    o << mesh.centres.size() << ' ' << mesh.edges.size() << ' ' << mesh.triangles.size() << '\n';
    for (std::size_t i = 0; i < mesh.centres.size(); ++i)
        o << "v " << mesh.centres[i].x() << ' ' << mesh.centres[i].y() << ' ' << mesh.centres[i].z() << ' '
          << mesh.radii[i] << '\n';
    for (const auto& e : mesh.edges) o << "e " << e[0] << ' ' << e[1] << '\n';
    for (const Tri& t : mesh.triangles) o << "f " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
    writeTextFile(path, o.text);
}

void writeMedialMeshPly(const std::string& path, const MedialMesh& mesh) {
    const auto lone = edgesInNoTriangle(mesh);
    NumberText o;
    o << "ply\nformat ascii 1.0\ncomment medialoop medial mesh: vertices are medial spheres (centre, radius, foot "
         "point index, status 0 converged 1 unbounded 2 focal 3 iteration-cap 4 singular)\n"
      << "element vertex " << mesh.centres.size()
      << "\nproperty double x\nproperty double y\nproperty double z\nproperty double radius\nproperty int foot\n"
         "property uchar status\n"
      << "element face " << mesh.triangles.size() << "\nproperty list uchar int vertex_indices\n"
      << "element edge " << lone.size() << "\nproperty int vertex1\nproperty int vertex2\nend_header\n";
    for (std::size_t i = 0; i < mesh.centres.size(); ++i)
        o << mesh.centres[i].x() << ' ' << mesh.centres[i].y() << ' ' << mesh.centres[i].z() << ' ' << mesh.radii[i]
          << ' ' << mesh.foot[i] << ' ' << int(mesh.status[i]) << '\n';
    for (const Tri& t : mesh.triangles) o << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
    for (const auto& e : lone) o << e[0] << ' ' << e[1] << '\n';
    writeTextFile(path, o.text);
}

void writeMedialMeshObj(const std::string& path, const MedialMesh& mesh) {
    NumberText o;
    // The edges in no triangle stay in the .ma and .ply files: "l" lines are valid OBJ, but
    // several readers (CGAL's among them) refuse them.
    o << "# medialoop medial mesh: " << mesh.centres.size() << " spheres (radii and the " << edgesInNoTriangle(mesh).size()
      << " edges in no triangle in the .ma and .ply files), " << mesh.triangles.size() << " triangles\n";
    for (const Vec3& c : mesh.centres) o << "v " << c.x() << ' ' << c.y() << ' ' << c.z() << '\n';
    for (const Tri& t : mesh.triangles) o << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
    writeTextFile(path, o.text);
}

}  // namespace medialoop
