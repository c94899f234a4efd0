// medialoop.medial_axis and medialoop.MedialAxis: the pipeline up to the medial spheres, the MA
// soups and the lfs oracle (core's pipeline/Pipeline.h, the stages `medialoop axis` runs).
#include "bindings.h"
#include "pipeline_args.h"

#include "medialoop/medial/LfsOracle.h"

namespace medialoop::python {
namespace {

py::tuple statusNames() {
    py::list names;
    for (int k = 0; k < kSphereStatusCount; ++k) names.append(toString(SphereStatus(k)));
    return py::tuple(names);
}

const std::vector<MedialSphere>& spheresOf(const PyMedialSide& s) {
    return s.side < 0 ? s.result->spheres->inner : s.result->spheres->outer;
}
const MedialSoup& soupOf(const PyMedialSide& s) { return s.side < 0 ? s.result->axis->inner : s.result->axis->outer; }

template <class Get>
py::array_t<double> sphereVec3(const PyMedialSide& s, Get get) {
    const auto& v = spheresOf(s);
    py::array_t<double> a = newVec3(v.size());
    auto w = a.mutable_unchecked<2>();
    for (std::size_t i = 0; i < v.size(); ++i) {
        const Vec3 p = get(v[i]);
        for (int c = 0; c < 3; ++c) w(py::ssize_t(i), c) = p[c];
    }
    return a;
}

py::dict sideSummary(const PyMedialSide& s) {
    py::dict status;
    for (const MedialSphere& m : spheresOf(s)) {
        py::str k(toString(m.status));
        status[k] = status.contains(k) ? status[k].cast<long>() + 1 : 1L;
    }
    py::dict d;
    d["spheres"] = spheresOf(s).size();
    d["status"] = status;
    d["triangles"] = soupOf(s).triangles.size();
    d["triangles_left_out_unbounded"] = soupOf(s).droppedTriangles;
    return d;
}

py::array_t<double> footPositions(const PipelineResult& r) {
    const auto& v = r.foot->vertices;
    py::array_t<double> a = newVec3(v.size());
    auto w = a.mutable_unchecked<2>();
    for (std::size_t i = 0; i < v.size(); ++i)
        for (int c = 0; c < 3; ++c) w(py::ssize_t(i), c) = v[i].geom.p[c];
    return a;
}

py::object lfsAt(const PyMedialAxis& ax, const DoubleArray& points, bool returnSide, int threads) {
    const std::vector<Vec3> q = toPoints(points, "points");
    Run run(py::none(), threads);
    std::vector<LfsSide> side;
    auto values = std::make_shared<const std::vector<double>>(run([&] { return ax.result->lfs->lfs(q, side); }));
    py::array lfs = py::array_t<double>(std::vector<py::ssize_t>{py::ssize_t(values->size())}, values->data());
    if (!returnSide) return std::move(lfs);
    py::array_t<std::int8_t> s(std::vector<py::ssize_t>{py::ssize_t(side.size())});
    auto w = s.mutable_unchecked<1>();
    for (std::size_t i = 0; i < side.size(); ++i) w(py::ssize_t(i)) = std::int8_t(side[i]);
    return py::make_tuple(lfs, s);
}

}  // namespace

py::dict axisSummary(const PyMedialAxis& ax) {
    py::dict d;
    d["tau_mesh"] = ax.result->spheres->tauMesh;
    d["inner"] = sideSummary(PyMedialSide{ax.result, -1});
    d["outer"] = sideSummary(PyMedialSide{ax.result, +1});
    return d;
}

PyMedialAxis computeMedialAxis(std::shared_ptr<ControlMesh> mesh, const PipelineArgs& a) {
    PipelineParams p = a.params(*mesh);
    Run run(a.progress, a.threads);
    PyMedialAxis ax;
    ax.result = runPipelineOn(*mesh, p, run);
    ax.mesh = std::move(mesh);
    return ax;
}

void bindAxis(py::module_& m) {
    m.attr("STATUS_NAMES") = statusNames();

    py::class_<PyMedialSide>(m, "MedialSide", R"doc(
One side of the medial axis (inner: spheres inside the surface, along -n; outer: outside).
Per foot point i (the vertices of the foot-point tessellation, MedialAxis.feet): the maximal empty
tangent sphere's centre and radius, its second touch point and its status; and the MA soup,
the foot tessellation's triangles over the bounded spheres' centres.
)doc")
        .def_property_readonly("centres", [](const PyMedialSide& s) { return sphereVec3(s, [](const MedialSphere& m) { return m.centre; }); },
                               "(n, 3) float64 sphere centres, one per foot point (spheres_<side>.csv cx, cy, cz).")
        .def_property_readonly(
            "radii",
            [](const PyMedialSide& s) {
                const auto& v = spheresOf(s);
                py::array_t<double> a(std::vector<py::ssize_t>{py::ssize_t(v.size())});
                auto w = a.mutable_unchecked<1>();
                for (std::size_t i = 0; i < v.size(); ++i) w(py::ssize_t(i)) = v[i].radius;
                return a;
            },
            "(n,) float64 sphere radii (unbounded spheres: 1e6 D).")
        .def_property_readonly("feet", [](const PyMedialSide& s) { return footPositions(*s.result); },
                               "(n, 3) float64 foot points on the limit surface (the same for both sides).")
        .def_property_readonly("touch", [](const PyMedialSide& s) { return sphereVec3(s, [](const MedialSphere& m) { return m.touch; }); },
                               "(n, 3) float64 second touch points.")
        .def_property_readonly(
            "status",
            [](const PyMedialSide& s) {
                const auto& v = spheresOf(s);
                py::array_t<std::int8_t> a(std::vector<py::ssize_t>{py::ssize_t(v.size())});
                auto w = a.mutable_unchecked<1>();
                for (std::size_t i = 0; i < v.size(); ++i) w(py::ssize_t(i)) = std::int8_t(v[i].status);
                return a;
            },
            "(n,) int8 sphere status, an index into medialoop.STATUS_NAMES (0 converged, 1 unbounded, 2 focal, "
            "3 iteration-cap, 4 singular).")
        .def_property_readonly("status_names", [](const PyMedialSide&) { return statusNames(); },
                               "The names of the status values: medialoop.STATUS_NAMES.")
        .def_property_readonly(
            "soup",
            [](const PyMedialSide& s) {
                const MedialSoup& soup = soupOf(s);
                return py::make_tuple(viewVec3(soup.points, s.result), viewTris(soup.triangles, s.result));
            },
            "(V (n, 3), F (k, 3)): the MA soup (ma_<side>.obj); V has unbounded spheres' points too, no triangle uses them.")
        .def_property_readonly("soup_radii", [](const PyMedialSide& s) { return viewDoubles(soupOf(s).radii, s.result); },
                               "(n,) float64 radius at each soup vertex (ma_<side>.ma).")
        .def_property_readonly("summary", &sideSummary, "dict: spheres, status counts, triangles, triangles_left_out_unbounded.")
        .def("__len__", [](const PyMedialSide& s) { return spheresOf(s).size(); }, "Number of spheres (foot points).")
        .def("__repr__", [](const PyMedialSide& s) {
            return std::string("<medialoop.MedialSide ") + (s.side < 0 ? "inner" : "outer") + ": " +
                   std::to_string(spheresOf(s).size()) + " spheres, " + std::to_string(soupOf(s).triangles.size()) +
                   " soup triangles>";
        });

    py::class_<PyMedialAxis>(m, "MedialAxis", R"doc(
The inner and outer medial axis of a limit surface and its local feature size: the result of
medialoop.medial_axis (what `medialoop axis` writes). lfs(q) is the distance from q to the
nearer MA soup, divided by 1 + eta (the soups' stated relative lfs error, lfs_error).
)doc")
        .def_property_readonly("inner", [](const PyMedialAxis& a) { return PyMedialSide{a.result, -1}; }, "MedialSide inside.")
        .def_property_readonly("outer", [](const PyMedialAxis& a) { return PyMedialSide{a.result, +1}; }, "MedialSide outside.")
        .def_property_readonly("feet", [](const PyMedialAxis& a) { return footPositions(*a.result); },
                               "(n, 3) float64 foot points (vertices of the foot tessellation at level l).")
        .def_property_readonly(
            "foot_triangles", [](const PyMedialAxis& a) { return viewTris(a.result->foot->triangles, a.result); },
            "(k, 3) int32 triangles of the foot tessellation (the soups' connectivity).")
        .def("lfs", &lfsAt, py::arg("points"), py::arg("return_side") = false, py::kw_only(), py::arg("threads") = 0,
             R"doc(lfs(points (k, 3), return_side=False) -> (k,) float64

Local feature size at the points (meant for points on the surface). return_side=True also
returns a (k,) int8 array: -1 where the inner soup is nearer, +1 the outer.)doc")
        .def_property_readonly("tau_mesh", [](const PyMedialAxis& a) { return a.result->spheres->tauMesh; },
                               "tau_mesh = D 10^-m, the sphere search's tolerance.")
        .def_property_readonly("lfs_error", [](const PyMedialAxis& a) { return lfsErrorDict(*a.result); },
                               "dict (eta, eta_uniform, target, rounds, ...) of the lfs error estimate, or None.")
        .def_property_readonly("parameters", [](const PyMedialAxis& a) { return paramsDict(a.result->params); },
                               "dict of the parameters (summary.json's 'parameters').")
        .def_property_readonly("summary", &axisSummary, "dict: tau_mesh and per side spheres, status counts, triangles.")
        .def_property_readonly("timings", [](const PyMedialAxis& a) { return timingsDict(*a.result); },
                               "dict stage -> seconds of the stages this call computed.")
        .def_property_readonly("from_cache", [](const PyMedialAxis& a) { return a.result->axisFromCache; },
                               "Whether the spheres came from the medial-axis cache (cache=True).")
        .def_property_readonly("mesh", [](const PyMedialAxis& a) { return a.mesh; }, "The ControlMesh.")
        .def("__repr__", [](const PyMedialAxis& a) {
            return "<medialoop.MedialAxis l=" + std::to_string(a.result->params.level) + ": " +
                   std::to_string(a.result->foot->vertices.size()) + " foot points>";
        });

    m.def(
        "medial_axis",
        [](std::shared_ptr<ControlMesh> mesh, int level, int startLevel, int tolExp, const std::string& evaluator,
           const std::string& method, int approxLevel, int singularRings, const std::string& search, double lfsErrorTarget,
           double nearFocalAccuracy, bool cache, py::object cacheDir, bool force, py::object progress, int threads) {
            return computeMedialAxis(std::move(mesh),
                                     PipelineArgs{level, startLevel, tolExp, evaluator, method, approxLevel, singularRings,
                                                  search, lfsErrorTarget, nearFocalAccuracy, cache, std::move(cacheDir),
                                                  force, std::move(progress), threads});
        },
        py::arg("mesh"), MEDIALOOP_PIPELINE_ARGS, R"doc(medial_axis(mesh, level=4, start_level=16, tol_exp=6, evaluator='bfr', method='smooth', *, ...) -> MedialAxis

The inner and outer medial axis at foot-point level l (`medialoop axis`): maximal empty tangent
spheres at the vertices of the level-l tessellation, the MA soups over them and the lfs oracle.
  level             foot-point tessellation level l (1..128)
  start_level       l', Newton start values (1..256)
  tol_exp           m: tau_mesh = D 10^-m (1..15)
  evaluator         'bfr' or 'exact'
  method            'smooth', 'poles', 'shrinking-points' or 'power-shape'
  approx_level      Bfr's Gregory end-cap depth (1..10)
  singular_rings    foot-point rings toward singular EVs (0..20)
  search            'shrinking' or 'bisection'
  lfs_error_target  refine foot points until the soups' lfs error is below it (0: off)
  near_focal_accuracy  relative radius accuracy near focal points (0: off)
  cache, cache_dir  reuse and store spheres in the medial-axis cache (default off here)
  force             run above the size limit (2e6 foot points)
  progress          callable(stage: str, fraction: float), called from the computing threads
  threads           worker threads (0: all cores), like -j
Bad parameters raise ValueError, Ctrl-C (or a progress callback that raises) stops the stage.)doc");
}

}  // namespace medialoop::python
