// medialoop.MedialMesh: the clean medial mesh of a medial axis (core's medial/MedialMesh.h, what
// `medialoop medial-mesh` writes), its simplification, checks and files.
#include "bindings.h"
#include "pipeline_args.h"

#include "medialoop/base/Parameters.h"
#include "medialoop/io/MedialMeshIO.h"
#include "medialoop/medial/MedialEnvelope.h"
#include "medialoop/medial/MedialMeshCheck.h"
#include "medialoop/medial/MedialMeshPruning.h"
#include "medialoop/medial/MedialMeshSimplification.h"

#include <filesystem>

namespace medialoop::python {
namespace {

struct PyMedialMesh {
    std::shared_ptr<const MedialMesh> mesh;
    std::shared_ptr<const PipelineResult> result;  // the run it is of: its limit surface
    MedialSide side = MedialSide::Inner;
};

MedialSide parseSide(const std::string& s) {
    if (s == "inner") return MedialSide::Inner;
    if (s == "outer") return MedialSide::Outer;
    throw InputError("side must be 'inner' or 'outer', got '" + s + "'");
}

py::dict topologyDict(const MedialMesh& m) {
    const MedialMeshTopology t = medialMeshTopology(m);
    py::dict d;
    d["vertices"] = t.vertices;
    d["edges"] = t.edges;
    d["triangles"] = t.triangles;
    d["tetrahedra"] = t.tetrahedra;
    d["euler_characteristic"] = t.eulerCharacteristic;
    d["components"] = t.components;
    d["rim_edges"] = t.rimEdges;
    d["non_manifold_edges"] = t.nonManifoldEdges;
    d["lone_edges"] = t.loneEdges;
    return d;
}

}  // namespace

void bindMedialMesh(py::module_& m) {
    py::class_<PyMedialMesh>(m, "MedialMesh", R"doc(
A clean medial mesh of one side (MedialAxis.medial_mesh): one sheet per part of the medial axis,
no crossing triangles, the solid's topology (inner side: Euler characteristic 1 - genus).
Vertices are medial spheres (centre, radius, foot point index, status).
)doc")
        .def_property_readonly("centres", [](const PyMedialMesh& s) { return viewVec3(s.mesh->centres, s.mesh); },
                               "(n, 3) float64 sphere centres.")
        .def_property_readonly("radii", [](const PyMedialMesh& s) { return viewDoubles(s.mesh->radii, s.mesh); },
                               "(n,) float64 sphere radii.")
        .def_property_readonly(
            "feet",
            [](const PyMedialMesh& s) {
                py::array_t<long long> a(std::vector<py::ssize_t>{py::ssize_t(s.mesh->foot.size())});
                auto w = a.mutable_unchecked<1>();
                for (std::size_t i = 0; i < s.mesh->foot.size(); ++i) w(py::ssize_t(i)) = s.mesh->foot[i];
                return a;
            },
            "(n,) int64: each vertex's foot point (an index into MedialAxis.feet; -1 after simplify moved it).")
        .def_property_readonly(
            "edges",
            [](const PyMedialMesh& s) {
                py::array_t<int> a(std::vector<py::ssize_t>{py::ssize_t(s.mesh->edges.size()), 2});
                auto w = a.mutable_unchecked<2>();
                for (std::size_t i = 0; i < s.mesh->edges.size(); ++i)
                    for (int c = 0; c < 2; ++c) w(py::ssize_t(i), c) = s.mesh->edges[i][std::size_t(c)];
                return a;
            },
            "(k, 2) int32 every edge, those of triangles and those of none.")
        .def_property_readonly("triangles", [](const PyMedialMesh& s) { return viewTris(s.mesh->triangles, s.mesh); },
                               "(f, 3) int32 triangles.")
        .def_property_readonly("topology", [](const PyMedialMesh& s) { return topologyDict(*s.mesh); },
                               "dict: vertices, edges, triangles, euler_characteristic, components, rim/non-manifold/lone edges.")
        .def("self_intersections", [](const PyMedialMesh& s) { return medialMeshSelfIntersections(*s.mesh); },
             "Pairs of triangles that cross (exact predicates); 0 for a clean mesh.")
        .def(
            "envelope_error",
            [](const PyMedialMesh& s, int level) {
                if (s.side != MedialSide::Inner) throw InputError("envelope_error: the outer side's spheres miss the convex parts");
                const EnvelopeError e = medialEnvelopeError(*s.mesh, *s.result->surface, level, s.side);
                py::dict d;
                d["hausdorff_D"] = e.hausdorff;
                d["surface_to_envelope_D"] = e.surfaceToEnvelope;
                d["mean_surface_to_envelope_D"] = e.meanSurfaceToEnvelope;
                d["envelope_outside_D"] = e.envelopeOutside;
                d["surface_samples"] = e.surfaceSamples;
                return d;
            },
            py::arg("level") = 8,
            "envelope_error(level=8) -> dict: the envelope's two-sided error to the limit surface in D, at the "
            "level-l tessellation's vertices (inner side).")
        .def(
            "simplify",
            [](const PyMedialMesh& s, int spheres) {
                checkRange(kMedialMeshSpheres, spheres);
                MedialSimplificationOptions o;
                o.targetVertices = spheres;
                PyMedialMesh out = s;
                {
                    py::gil_scoped_release release;
                    out.mesh = std::make_shared<const MedialMesh>(simplifyMedialMesh(*s.mesh, o));
                }
                return out;
            },
            py::arg("spheres"),
            "simplify(spheres) -> MedialMesh with that many spheres (Q-MAT's sphere quadric error; topology kept, no "
            "crossings made).")
        .def(
            "write",
            [](const PyMedialMesh& s, const std::string& path) {
                const std::string ext = std::filesystem::path(path).extension().string();
                if (ext == ".ma") writeMedialMeshMa(path, *s.mesh);
                else if (ext == ".ply") writeMedialMeshPly(path, *s.mesh);
                else if (ext == ".obj") writeMedialMeshObj(path, *s.mesh);
                else throw InputError("write: use a .ma, .ply or .obj path, got '" + path + "'");
            },
            py::arg("path"), "write(path): .ma (Q-MAT's layout), .ply (with radii) or .obj, atomically.")
        .def("__len__", [](const PyMedialMesh& s) { return s.mesh->centres.size(); })
        .def("__repr__", [](const PyMedialMesh& s) {
            return "<medialoop.MedialMesh " + std::string(s.side == MedialSide::Inner ? "inner" : "outer") + ": " +
                   std::to_string(s.mesh->centres.size()) + " spheres, " + std::to_string(s.mesh->triangles.size()) +
                   " triangles>";
        });

    // A method of MedialAxis (axis_bindings.cpp defines the class).
    py::object axis = m.attr("MedialAxis");
    py::cpp_function medialMesh(
        [](const PyMedialAxis& ax, const std::string& side, double prune) {
            const MedialSide s = parseSide(side);
            if (!(prune >= 0 && prune < 180)) throw InputError("prune must be in [0, 180) degrees");
            PyMedialMesh out;
            out.result = ax.result;
            out.side = s;
            py::gil_scoped_release release;
            out.mesh = std::make_shared<const MedialMesh>(buildPrunedMedialMesh(*ax.result->foot, *ax.result->spheres, s, prune));
            return out;
        },
        py::name("medial_mesh"), py::is_method(axis), py::arg("side") = "inner", py::arg("prune") = 30.0,
        R"doc(medial_mesh(side='inner', prune=30.0) -> MedialMesh

The clean medial mesh of one side (`medialoop medial-mesh`): power crust's power shape of both
sides' medial balls collapsed to sheets, pruned where its spheres see their two touch points
under less than prune degrees (0: not pruned).)doc");
    axis.attr("medial_mesh") = medialMesh;
}

}  // namespace medialoop::python
