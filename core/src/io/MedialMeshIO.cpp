#include "medialoop/io/MedialMeshIO.h"
#include "medialoop/base/AtomicFile.h"
#include "medialoop/base/Errors.h"
#include "medialoop/base/NumberText.h"

#include <cmath>
#include <fstream>
#include <sstream>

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

MedialMesh readMedialMeshMa(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError("cannot read medial mesh file: " + path);
    auto fail = [&](const std::string& why) { throw InputError("corrupt .ma file " + path + ": " + why); };
    std::string line;
    long nv = -1, ne = -1, nf = -1;
    if (!std::getline(in, line) || !(std::istringstream(line) >> nv >> ne >> nf) || nv < 0 || ne < 0 || nf < 0)
        fail("the first line is not 'nv ne nf'");
    // Each line is at least 8 bytes: counts beyond the file's size are a lie, not a reason to
    // reserve gigabytes.
    in.seekg(0, std::ios::end);
    const long long bytes = in.tellg();
    in.seekg(0);
    std::getline(in, line);
    if (double(nv) + double(ne) + double(nf) > double(bytes) / 4 + 1) fail("the counts exceed what the file can hold");
    MedialMesh m;
    std::set<std::array<int, 2>> edges;
    long lineNo = 1;
    auto next = [&](const char* tag) {
        ++lineNo;
        if (!std::getline(in, line)) fail("it ends before line " + std::to_string(lineNo));
        std::istringstream ls(line);
        std::string t;
        if (!(ls >> t) || t != tag) fail("line " + std::to_string(lineNo) + " is not a '" + tag + "' line");
        return ls;
    };
    auto index = [&](long long i) {
        if (i < 0 || i >= nv) fail("line " + std::to_string(lineNo) + ": vertex index " + std::to_string(i) + " out of range");
        return int(i);
    };
    for (long i = 0; i < nv; ++i) {
        std::istringstream ls = next("v");
        double x, y, z, r;
        if (!(ls >> x >> y >> z >> r) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) || !(r > 0) ||
            !std::isfinite(r))
            fail("line " + std::to_string(lineNo) + ": not 'v x y z r' with finite numbers and r > 0");
        m.centres.emplace_back(x, y, z);
        m.radii.push_back(r);
    }
    for (long i = 0; i < ne; ++i) {
        std::istringstream ls = next("e");
        long long a, b;
        if (!(ls >> a >> b)) fail("line " + std::to_string(lineNo) + ": not 'e i j'");
        const int ia = index(a), ib = index(b);
        if (ia == ib) fail("line " + std::to_string(lineNo) + ": an edge from a vertex to itself");
        edges.insert({std::min(ia, ib), std::max(ia, ib)});
    }
    std::set<Tri> triangles;
    for (long i = 0; i < nf; ++i) {
        std::istringstream ls = next("f");
        long long a, b, c;
        if (!(ls >> a >> b >> c)) fail("line " + std::to_string(lineNo) + ": not 'f i j k'");
        Tri t{index(a), index(b), index(c)};
        std::sort(t.begin(), t.end());
        if (t[0] == t[1] || t[1] == t[2]) fail("line " + std::to_string(lineNo) + ": a triangle with a repeated vertex");
        triangles.insert(t);
        for (int k = 0; k < 3; ++k) edges.insert({std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])});
    }
    m.foot.assign(m.centres.size(), -1);
    m.status.assign(m.centres.size(), SphereStatus::Converged);
    m.edges.assign(edges.begin(), edges.end());
    m.triangles.assign(triangles.begin(), triangles.end());
    return m;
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
