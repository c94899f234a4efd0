#include "medialoop/mesh/MeshIO.h"
#include "base/CgalKernel.h"
#include "mesh/MeshHeaderCheck.h"
#include "medialoop/base/AtomicFile.h"
#include "medialoop/base/Errors.h"
#include "medialoop/base/NumberText.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace medialoop {
namespace fs = std::filesystem;
using cgal::Kernel;

static std::string lowerExtension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

PolygonSoup readPolygonSoup(const std::string& path) {
    std::error_code ec;
    if (!fs::exists(path, ec)) throw InputError("missing file: " + path);
    if (fs::is_directory(path, ec)) throw InputError("not a file: " + path + " is a directory");
    const std::uintmax_t fileSize = fs::file_size(path, ec);
    if (ec || fileSize == 0) throw InputError((ec ? "unreadable file: " : "empty file: ") + path);
    // The readers say only that they failed; the system says why a file cannot be opened.
    if (!std::ifstream(path)) throw InputError("cannot read " + path + ": " + std::strerror(errno));
    const std::string ext = lowerExtension(path);
    if (ext != ".obj" && ext != ".off" && ext != ".ply" && ext != ".stl")
        throw InputError("unsupported mesh format '" + ext + "': " + path + " (use .obj, .off, .ply or .stl)");

    // CGAL sizes its vectors from these headers' counts before reading any element.
    if (ext == ".ply") checkPlyHeader(path, fileSize);
    if (ext == ".off") checkOffHeader(path, fileSize);
    std::vector<Kernel::Point_3> pts;
    std::vector<std::vector<std::size_t>> polys;
    bool ok = false;
    try {
        ok = CGAL::IO::read_polygon_soup(path, pts, polys, CGAL::parameters::verbose(false));
    } catch (const std::exception&) {
        ok = false;
    }
    // CGAL's OBJ reader keeps a face whose index is past the vertex list but reports failure;
    // name that problem rather than a generic read error. (Its OFF reader replaces such an
    // index by 0, so there only the generic message is possible.)
    for (std::size_t f = 0; f < polys.size(); ++f)
        for (std::size_t i : polys[f])
            if (i >= pts.size())
                throw InputError("corrupt mesh: face " + std::to_string(f) + " references vertex " +
                                 std::to_string(i) + " of " + std::to_string(pts.size()) + " (index out of range)");
    if (!ok && ext == ".obj")
        if (const std::string why = objVertexProblem(path); !why.empty())
            throw InputError("corrupt or unreadable obj file: " + path + " (" + why + ")");
    if (!ok) throw InputError("corrupt or unreadable " + ext.substr(1) + " file: " + path);
    if (polys.empty()) throw InputError("empty mesh: " + path + " has no faces");

    if (ext == ".stl") CGAL::Polygon_mesh_processing::merge_duplicate_points_in_polygon_soup(pts, polys);

    PolygonSoup soup;
    soup.points.reserve(pts.size());
    for (const auto& p : pts) soup.points.emplace_back(p.x(), p.y(), p.z());
    soup.polygons.reserve(polys.size());
    for (std::size_t f = 0; f < polys.size(); ++f) {
        std::vector<int> poly;
        poly.reserve(polys[f].size());
        for (std::size_t i : polys[f]) poly.push_back(int(i));
        soup.polygons.push_back(std::move(poly));
    }
    return soup;
}

void writeObj(const std::string& path, const TriMesh& mesh, const ObjWriteOptions& opts) {
    NumberText out;
    out.text.reserve(mesh.points.size() * 64 + mesh.faces.size() * 24);
    std::istringstream header(opts.header);
    for (std::string line; std::getline(header, line);) out << "# " << line << '\n';
    for (std::size_t i = 0; i < mesh.points.size(); ++i) {
        const Vec3& p = mesh.points[i];
        out << "v " << p.x() << ' ' << p.y() << ' ' << p.z();
        if (opts.colors) {
            const Vec3& c = (*opts.colors)[i];
            out << ' ';
            out.rounded(c.x(), 4) << ' ';
            out.rounded(c.y(), 4) << ' ';
            out.rounded(c.z(), 4);
        }
        out << '\n';
    }
    if (opts.normals)
        for (const Vec3& n : *opts.normals) out << "vn " << n.x() << ' ' << n.y() << ' ' << n.z() << '\n';
    for (const Tri& f : mesh.faces) {
        out << 'f';
        for (int i : f) {
            out << ' ' << i + 1;
            if (opts.normals) out << "//" << i + 1;
        }
        out << '\n';
    }
    writeTextFile(path, out.text);
}

void writeMesh(const std::string& path, const TriMesh& mesh) {
    const std::string ext = lowerExtension(path);
    if (ext == ".obj") return writeObj(path, mesh);
    if (ext != ".off" && ext != ".ply" && ext != ".stl")
        throw InputError("unsupported output format '" + ext + "': " + path + " (use .obj, .off, .ply or .stl)");
    std::vector<Kernel::Point_3> pts;
    for (const Vec3& p : mesh.points) pts.emplace_back(p.x(), p.y(), p.z());
    std::vector<std::vector<std::size_t>> polys;
    for (const Tri& f : mesh.faces) polys.push_back({std::size_t(f[0]), std::size_t(f[1]), std::size_t(f[2])});
    // CGAL picks the format from the extension, which the temporary keeps.
    writeFileAtomically(path, [&](const std::string& tmp) {
        return CGAL::IO::write_polygon_soup(tmp, pts, polys, CGAL::parameters::stream_precision(17));
    });
}

}  // namespace medialoop
