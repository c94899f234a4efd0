// medialoop.ControlMesh and medialoop.load_mesh: a validated Loop control mesh (core's
// mesh/MeshValidation.h, the same checks and messages as `medialoop validate`).
#include "bindings.h"

#include "medialoop/mesh/ExtraordinaryVertices.h"
#include "medialoop/mesh/MeshIO.h"
#include "medialoop/surface/SelfIntersection.h"

#include <pybind11/stl/filesystem.h>

namespace medialoop::python {
namespace {

std::shared_ptr<ControlMesh> fromValidated(ValidatedMesh vm, std::string source) {
    auto m = std::make_shared<ControlMesh>();
    m->mesh = std::make_shared<const ValidatedMesh>(std::move(vm));
    m->source = std::move(source);
    return m;
}

std::shared_ptr<ControlMesh> fromArrays(const DoubleArray& vertices, const IntArray& faces) {
    PolygonSoup soup;
    soup.points = toPoints(vertices, "vertices");
    if (faces.ndim() != 2 || faces.shape(1) != 3)
        throw InputError("faces must be a (k, 3) integer array of vertex indices (triangles)");
    auto f = faces.unchecked<2>();
    for (py::ssize_t i = 0; i < faces.shape(0); ++i) {
        std::vector<int> poly(3);
        for (int c = 0; c < 3; ++c) {
            const long long v = f(i, c);
            // validateControlMesh names the first index out of range; keep it an int.
            poly[std::size_t(c)] = v < 0 ? -1 : v > (1LL << 30) ? (1 << 30) : int(v);
        }
        soup.polygons.push_back(std::move(poly));
    }
    return fromValidated(validateControlMesh(soup), "<arrays>");
}

}  // namespace

void bindMesh(py::module_& m) {
    py::class_<ControlMesh, std::shared_ptr<ControlMesh>>(m, "ControlMesh", R"doc(
A Loop control mesh: closed, connected, oriented, manifold triangles with finite coordinates
(validated on construction; a bad mesh raises ValueError with the same one-line message as
`medialoop validate`). Repairs made (flipped orientation, unused vertices dropped) are listed in
`warnings`.

    m = medialoop.ControlMesh(vertices, faces)   # (n, 3) float64, (k, 3) int
    m = medialoop.load_mesh("assets/hand480.off")
)doc")
        .def(py::init(&fromArrays), py::arg("vertices"), py::arg("faces"),
             "ControlMesh(vertices (n, 3) float, faces (k, 3) int): validate and keep a control mesh.")
        .def_property_readonly(
            "vertices", [](const ControlMesh& c) { return viewVec3(c.mesh->mesh.points, c.mesh); },
            "(n, 3) float64 control vertices (read-only view; after validation's repairs).")
        .def_property_readonly(
            "faces", [](const ControlMesh& c) { return viewTris(c.mesh->mesh.faces, c.mesh); },
            "(k, 3) int32 triangles, oriented outward (read-only view).")
        .def_property_readonly(
            "warnings", [](const ControlMesh& c) { return c.mesh->warnings; },
            "Repairs validation made and, once a limit surface was built, a self-intersection warning.")
        .def_property_readonly(
            "statistics", [](const ControlMesh& c) { return statisticsDict(c.mesh->stats); },
            "dict: vertices, edges, faces, genus, extraordinary_vertices, valence_histogram, diameter D, volume.")
        .def_property_readonly("diameter", [](const ControlMesh& c) { return c.mesh->stats.diameter; },
                               "Bounding-box diagonal D of the control mesh: the unit of every tolerance.")
        .def_property_readonly("source", [](const ControlMesh& c) { return c.source; },
                               "The file it was read from, or '<arrays>'.")
        .def_property_readonly(
            "extraordinary",
            [](const ControlMesh& c) {
                py::list out;
                for (const ExtraordinaryVertex& ev : extraordinaryVertices(c.mesh->mesh)) {
                    py::dict d;
                    d["vertex"] = ev.vertex;
                    d["valence"] = ev.eigen.valence;
                    d["lambda1"] = ev.eigen.lambda1;
                    d["mu"] = ev.eigen.mu;
                    d["nu"] = ev.eigen.nu;
                    d["alpha"] = ev.eigen.alpha;
                    d["singular"] = ev.singular();
                    out.append(d);
                }
                return out;
            },
            R"doc(Extraordinary vertices (valence != 6) in vertex order, one dict each: vertex, valence,
lambda1 (subdominant eigenvalue of Loop's subdivision matrix), mu, nu, alpha (the limit surface
grows like rho^alpha there) and singular (unbounded curvature: valence 3 or >= 7, lfs = 0).)doc")
        .def(
            "validate",
            [](const ControlMesh& c, py::object progress, int threads) {
                // What `medialoop validate` does and prints with --json (CommandValidate.cpp).
                Run run(std::move(progress), threads);
                const SelfIntersectionReport si = run([&] {
                    const LimitSurface surface(c.mesh->mesh);
                    return checkSelfIntersections(surface, selfIntersectionCheckLevel(int(c.mesh->mesh.faces.size())),
                                                  run.cancel());
                });
                std::vector<std::string> warnings = c.mesh->warnings;
                if (si.intersectingPairs > 0)
                    warnings.push_back("the limit surface intersects itself: " + std::to_string(si.intersectingPairs) +
                                       " pairs of triangles of its level-" + std::to_string(si.level) +
                                       " tessellation cross (its medial axis and lfs are not defined)");
                py::dict d = statisticsDict(c.mesh->stats);
                d["extraordinary_by_valence"] = extraordinaryByValence(c.mesh->mesh);
                d["mesh"] = c.source;
                d["valid"] = true;
                d["warnings"] = warnings;
                py::dict ls;
                ls["self_intersecting"] = si.intersectingPairs > 0;
                ls["intersecting_triangle_pairs"] = si.intersectingPairs;
                ls["tessellation_level"] = si.level;
                ls["tessellation_triangles"] = si.triangles;
                d["limit_surface"] = ls;
                return d;
            },
            py::kw_only(), py::arg("progress") = py::none(), py::arg("threads") = 0,
            R"doc(validate() -> dict: the verdict of `medialoop validate --json`.

The mesh is valid (an invalid one never becomes a ControlMesh); this adds its statistics, the
extraordinary vertices by valence and whether the limit surface intersects itself (checked on
a tessellation; a fold has no medial axis): keys vertices, edges, faces, genus,
extraordinary_vertices, valence_histogram, diameter, volume, extraordinary_by_valence, mesh,
valid, warnings, limit_surface.)doc")
        .def("__repr__", [](const ControlMesh& c) {
            return "<medialoop.ControlMesh " + c.source + ": " + std::to_string(c.mesh->stats.vertices) + " vertices, " +
                   std::to_string(c.mesh->stats.faces) + " faces, genus " + std::to_string(c.mesh->stats.genus) + ">";
        });

    m.def(
        "load_mesh",
        [](const std::filesystem::path& path) { return fromValidated(loadControlMesh(path.string()), path.string()); },
        py::arg("path"),
        R"doc(load_mesh(path) -> ControlMesh

Reads and validates a control mesh (OBJ, OFF, PLY or STL). A missing, unreadable or invalid file
raises ValueError with core's one-line message (the one `medialoop validate` prints).)doc");
}

}  // namespace medialoop::python
