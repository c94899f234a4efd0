// medialoop.LimitSurface: the Loop limit surface of a control mesh (core's surface/LimitSurface.h,
// surface/Tessellation.h), evaluated at (face, u, v) and tessellated uniformly.
#include "bindings.h"

#include "medialoop/base/Parameters.h"
#include "medialoop/surface/Tessellation.h"

#include <tbb/parallel_for.h>

#include <cmath>

namespace medialoop::python {
namespace {

struct PySurface {
    std::shared_ptr<ControlMesh> mesh;
    std::shared_ptr<const LimitSurface> surface;
};

PySurface makeSurface(std::shared_ptr<ControlMesh> mesh, const std::string& evaluator, int approxLevel,
                      py::object progress, int threads) {
    LimitSurface::Options o;
    o.evaluator = LimitSurface::parseEvaluator(evaluator);
    checkRange(kApproxLevel, approxLevel);
    o.approxLevelSmooth = approxLevel;
    Run run(std::move(progress), threads);
    PySurface s;
    s.surface = run([&] { return std::make_shared<const LimitSurface>(mesh->mesh->mesh, o, run.callback(), run.cancel()); });
    s.mesh = std::move(mesh);
    return s;
}

// Flattened 1-d view of an array argument; ValueError unless it has N entries (N < 0: any).
template <class A>
void checkLength(const A& a, const char* what, py::ssize_t n) {
    if (a.ndim() != 1) throw InputError(std::string(what) + " must be a 1-d array");
    if (n >= 0 && a.shape(0) != n)
        throw InputError(std::string(what) + " has " + std::to_string(a.shape(0)) + " entries, face has " + std::to_string(n));
}

py::object evaluate(const PySurface& s, const IntArray& face, const DoubleArray& u, const DoubleArray& v,
                    bool derivatives) {
    checkLength(face, "face", -1);
    const py::ssize_t n = face.shape(0);
    checkLength(u, "u", n);
    checkLength(v, "v", n);
    const int patches = s.surface->numPatches();
    auto f = face.unchecked<1>();
    auto uu = u.unchecked<1>();
    auto vv = v.unchecked<1>();
    // The patch domain is the triangle u, v >= 0, u + v <= 1 (rounding slack of 1e-12).
    for (py::ssize_t i = 0; i < n; ++i) {
        if (f(i) < 0 || f(i) >= patches)
            throw InputError("face " + std::to_string(f(i)) + " out of range: the surface has " + std::to_string(patches) +
                             " patches (one per control face)");
        if (!(uu(i) >= 0 && vv(i) >= 0 && uu(i) + vv(i) <= 1 + 1e-12))
            throw InputError("(u, v) = (" + formatNumber(uu(i)) + ", " + formatNumber(vv(i)) + ") at index " +
                             std::to_string(i) + " is outside the patch domain u, v >= 0, u + v <= 1");
    }
    std::vector<SurfacePoint> out(static_cast<std::size_t>(n));
    {
        py::gil_scoped_release nogil;
        tbb::parallel_for(py::ssize_t(0), n, [&](py::ssize_t i) {
            out[std::size_t(i)] = s.surface->evaluate(int(f(i)), uu(i), vv(i));
        });
    }
    auto column = [&](Vec3 SurfacePoint::*field) {
        py::array_t<double> a = newVec3(std::size_t(n));
        auto w = a.mutable_unchecked<2>();
        for (py::ssize_t i = 0; i < n; ++i)
            for (int c = 0; c < 3; ++c) w(i, c) = (out[std::size_t(i)].*field)[c];
        return a;
    };
    if (!derivatives) return column(&SurfacePoint::p);
    py::dict d;
    d["position"] = column(&SurfacePoint::p);
    d["du"] = column(&SurfacePoint::du);
    d["dv"] = column(&SurfacePoint::dv);
    d["duu"] = column(&SurfacePoint::duu);
    d["duv"] = column(&SurfacePoint::duv);
    d["dvv"] = column(&SurfacePoint::dvv);
    py::array_t<double> normal = newVec3(std::size_t(n));
    auto w = normal.mutable_unchecked<2>();
    for (py::ssize_t i = 0; i < n; ++i) {
        const Vec3 nn = out[std::size_t(i)].normal();
        for (int c = 0; c < 3; ++c) w(i, c) = nn[c];
    }
    d["normal"] = normal;
    return std::move(d);
}

py::tuple tessellateSurface(const PySurface& s, int level, bool normals, py::object progress, int threads) {
    checkRange(kTessellationLevel, level);
    Run run(std::move(progress), threads);
    auto t = run([&] { return std::make_shared<const Tessellation>(tessellate(*s.surface, level, run.callback(), run.cancel())); });
    auto mesh = std::make_shared<const TriMesh>(t->mesh());
    py::array V = viewVec3(mesh->points, mesh), F = viewTris(mesh->faces, mesh);
    if (!normals) return py::make_tuple(V, F);
    auto n = std::make_shared<const std::vector<Vec3>>(t->normals());
    return py::make_tuple(V, F, viewVec3(*n, n));
}

}  // namespace

void bindSurface(py::module_& m) {
    py::class_<PySurface>(m, "LimitSurface", R"doc(
The smooth Loop limit surface of a control mesh, one patch per control face (patch k is face k
of m.faces). evaluator="bfr": OpenSubdiv's Bfr (Gregory end caps within 2^-approx_level of an
extraordinary vertex); "exact": Stam's exact evaluation there.

    s = medialoop.LimitSurface(m, evaluator="exact")
    p = s.evaluate(face, u, v)            # (n, 3)
    V, F = s.tessellate(8)                # what `medialoop tessellate -l 8` writes
)doc")
        .def(py::init(&makeSurface), py::arg("mesh"), py::arg("evaluator") = "bfr", py::arg("approx_level") = 6,
             py::kw_only(), py::arg("progress") = py::none(), py::arg("threads") = 0,
             "LimitSurface(mesh, evaluator='bfr'|'exact', approx_level=6, *, progress=None, threads=0)")
        .def("evaluate", &evaluate, py::arg("face"), py::arg("u"), py::arg("v"), py::arg("derivatives") = false,
             R"doc(evaluate(face (n,) int, u (n,), v (n,), derivatives=False)

Positions (n, 3) at (u, v) of patch face[i], (u, v) in the triangle u, v >= 0, u + v <= 1 (corner
i of the face at (0,0), (1,0), (0,1)). With derivatives=True a dict of (n, 3) arrays: position,
du, dv, duu, duv, dvv and the unit outward normal. ValueError for a face or (u, v) out of range.)doc")
        .def("tessellate", &tessellateSurface, py::arg("level"), py::arg("normals") = false, py::kw_only(),
             py::arg("progress") = py::none(), py::arg("threads") = 0,
             R"doc(tessellate(level, normals=False) -> (V (n, 3), F (k, 3)[, N (n, 3)])

The uniform tessellation at `level` segments per control edge (1..512), stitched into one closed
mesh; vertex i < m.vertices.shape[0] is control vertex i's limit point. Same vertices and
triangles as `medialoop tessellate`.)doc")
        .def_property_readonly("num_patches", [](const PySurface& s) { return s.surface->numPatches(); },
                               "Number of patches (control faces).")
        .def_property_readonly("diameter", [](const PySurface& s) { return s.surface->diameter(); },
                               "Bounding-box diagonal D of the limit surface.")
        .def_property_readonly("evaluator",
                               [](const PySurface& s) { return LimitSurface::toString(s.surface->options().evaluator); },
                               "'bfr' or 'exact'.")
        .def_property_readonly("mesh", [](const PySurface& s) { return s.mesh; }, "The ControlMesh.")
        .def("__repr__", [](const PySurface& s) {
            return "<medialoop.LimitSurface " + std::string(LimitSurface::toString(s.surface->options().evaluator)) + ", " +
                   std::to_string(s.surface->numPatches()) + " patches>";
        });
}

}  // namespace medialoop::python
