#include "medialoop/io/ResultIO.h"
#include "medialoop/base/Colormap.h"
#include "medialoop/mesh/MeshIO.h"
#include "medialoop/mesh/ShapeGenerators.h"

#include "medialoop/base/NumberText.h"

#include <algorithm>
#include <iomanip>
#include <set>
#include <sstream>

namespace medialoop {
namespace {
std::ostringstream precise() {
    std::ostringstream o;
    o << std::setprecision(17);
    return o;
}

}  // namespace

void writeSpheresCsv(const std::string& path, const Tessellation& foot, const std::vector<MedialSphere>& spheres) {
    NumberText o;
    o.text.reserve(spheres.size() * 320);
    o << "patch,u,v,fx,fy,fz,nx,ny,nz,cx,cy,cz,r,tpatch,tu,tv,tx,ty,tz,status\n";
    for (std::size_t i = 0; i < spheres.size(); ++i) {
        const SurfaceSample& f = foot.vertices[i];
        const MedialSphere& m = spheres[i];
        const Vec3 n = f.geom.normal();
        o << f.patch << ',' << f.u << ',' << f.v << ',' << f.geom.p.x() << ',' << f.geom.p.y() << ',' << f.geom.p.z()
          << ',' << n.x() << ',' << n.y() << ',' << n.z() << ',' << m.centre.x() << ',' << m.centre.y() << ','
          << m.centre.z() << ',' << m.radius << ',' << m.touchPatch << ',' << m.touchU << ',' << m.touchV << ','
          << m.touch.x() << ',' << m.touch.y() << ',' << m.touch.z() << ',' << toString(m.status) << '\n';
    }
    writeTextFile(path, o.text);
}

void writeSoupObj(const std::string& path, const MedialSoup& soup) {
    TriMesh m{soup.points, soup.triangles};
    ObjWriteOptions w;
    w.header = "medialoop medial-axis soup: " + std::to_string(soup.triangles.size()) + " triangles, " +
               std::to_string(soup.droppedTriangles) + " left out (unbounded spheres)";
    writeObj(path, m, w);
}

void writeSoupMa(const std::string& path, const MedialSoup& soup) {
    std::set<std::pair<int, int>> edges;
    for (const Tri& t : soup.triangles)
        for (int i = 0; i < 3; ++i) edges.insert(std::minmax(t[i], t[(i + 1) % 3]));
    NumberText o;
    o << soup.points.size() << ' ' << edges.size() << ' ' << soup.triangles.size() << '\n';
    for (std::size_t i = 0; i < soup.points.size(); ++i)
        o << "v " << soup.points[i].x() << ' ' << soup.points[i].y() << ' ' << soup.points[i].z() << ' '
          << soup.radii[i] << '\n';
    for (const auto& [a, b] : edges) o << "e " << a << ' ' << b << '\n';
    for (const Tri& t : soup.triangles) o << "f " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
    writeTextFile(path, o.text);
}

int writeSphereMeshes(const std::string& path, const std::vector<MedialSphere>& spheres, int count) {
    const TriMesh unit = makeIcosphere(2);
    TriMesh all;
    std::vector<std::size_t> picked;
    for (std::size_t i = 0; i < spheres.size(); ++i)
        if (spheres[i].status != SphereStatus::Unbounded) picked.push_back(i);
    const std::size_t n = std::min<std::size_t>(picked.size(), std::size_t(std::max(0, count)));
    if (n == 0) return 0;  // an empty OBJ would look like a failed write
    for (std::size_t j = 0; j < n; ++j) {
        const MedialSphere& m = spheres[picked[j * picked.size() / n]];
        const int base = int(all.points.size());
        for (const Vec3& p : unit.points) all.points.push_back(m.centre + m.radius * p);
        for (const Tri& t : unit.faces) all.faces.push_back({t[0] + base, t[1] + base, t[2] + base});
    }
    writeObj(path, all);
    return int(n);
}

void writeEpsMesh(const std::string& path, const EpsSampling& eps) {
    std::vector<Vec3> colours;
    for (const auto& s : eps.samples) colours.push_back(depthColour(s.depth, eps.maxDepth));
    ObjWriteOptions w;
    w.colors = &colours;
    w.header = "medialoop eps-sampling, eps = " + std::to_string(eps.eps) + ", vertex colour = recursion depth (max " +
               std::to_string(eps.maxDepth) + ")";
    writeObj(path, eps.mesh(), w);
}

void writeEpsPoints(const std::string& path, const EpsSampling& eps) {
    auto o = precise();
    o << "patch,u,v,x,y,z,depth,lfs\n";
    for (const auto& s : eps.samples)
        o << s.patch << ',' << s.u << ',' << s.v << ',' << s.p.x() << ',' << s.p.y() << ',' << s.p.z() << ','
          << s.depth << ',' << s.lfs << '\n';
    writeTextFile(path, o.str());
}

void writeEpsDepthCsv(const std::string& path, const EpsSampling& eps) {
    std::ostringstream o;
    o << "vertex,depth\n";
    for (std::size_t i = 0; i < eps.samples.size(); ++i) o << i << ',' << eps.samples[i].depth << '\n';
    writeTextFile(path, o.str());
}

}  // namespace medialoop
