// medialoop.eps_sample and medialoop.remesh: the eps-sampling with its triangulation
// (sampling/EpsSampling.h, `medialoop sample`) and the lfs-aware restricted-Delaunay remesh
// (sampling/LfsRemesh.h, `medialoop remesh`), both on the pipeline's lfs.
#include "bindings.h"
#include "pipeline_args.h"

#include "medialoop/base/Parameters.h"
#include "medialoop/sampling/EpsSizeEstimate.h"
#include "medialoop/sampling/LfsRemesh.h"
#include "medialoop/sampling/TriangleBudget.h"
#include "medialoop/surface/PatchBvh.h"

#include <cmath>

namespace medialoop::python {
namespace {

struct PyEpsSample {
    std::shared_ptr<ControlMesh> mesh;
    std::shared_ptr<const PipelineResult> result;
    std::shared_ptr<const EpsSampling> sampling;  // result->eps, or the triangle budget's fit
    double estimate = 0;                          // 0 with a triangle budget
    std::vector<std::pair<double, long>> probes;  // the budget's (eps, triangles) tried
};

struct PyRemesh {
    std::shared_ptr<ControlMesh> mesh;
    std::shared_ptr<const PipelineResult> result;
    std::shared_ptr<const Remesh> remesh;
    RemeshOptions options;
};

// The axis stages for PARAMS, from AXIS when it was computed on MESH.
std::shared_ptr<const PipelineResult> axisStages(std::shared_ptr<ControlMesh>& mesh, PipelineParams params, Run& run,
                                                 const py::object& axis) {
    std::shared_ptr<const PipelineResult> previous;
    if (!axis.is_none()) {
        const auto& ax = axis.cast<const PyMedialAxis&>();
        if (ax.mesh != mesh) throw InputError("axis was computed on another ControlMesh");
        previous = ax.result;
    }
    params.computeSampling = false;
    return runPipelineOn(*mesh, params, run, previous);
}

void checkDelta(double delta) {
    if (!(delta >= 0 && delta <= 1))
        throw InputError("delta must be in [0, 1] (units of D), got " + formatNumber(delta));
}

// The CLI's size guard (SizeGuard.cpp): the estimated triangle count of the eps-sampling,
// refused above 2e6 unless forced.
double checkedEstimate(const PipelineResult& r, const PipelineParams& p, bool force, Run& run) {
    const double estimate = run(
        [&] { return estimateEpsTriangles(*r.surface, *r.lfs, epsSamplingOptions(p, r.surface->diameter()), run.cancel()); });
    if (!force && estimate > kEpsTriangleLimit) {
        char text[160];
        std::snprintf(text, sizeof text, "eps %s would need ~%.2g triangles (limit %.2g); pass force=True to run anyway",
                      formatNumber(p.eps).c_str(), estimate, kEpsTriangleLimit);
        throw InputError(text);
    }
    return estimate;
}

PyEpsSample epsSample(std::shared_ptr<ControlMesh> mesh, double eps, const std::string& criterion, double delta,
                      long triangles, const PipelineArgs& a, const py::object& axis) {
    checkDelta(delta);
    PipelineParams p = a.params(*mesh);
    p.eps = eps;
    p.criterion = parseEpsCriterion(criterion);
    p.delta = delta;
    checkEps(eps);
    if (triangles < 0) throw InputError("triangles must be > 0 (0: by eps), got " + std::to_string(triangles));
    if (triangles > 0 && !a.force && double(triangles) > kEpsTriangleLimit)
        throw InputError("triangles " + std::to_string(triangles) + " is above the limit of 2e6 triangles; "
                         "pass force=True to run anyway");
    Run run(a.progress, a.threads);
    // As `medialoop sample`: the medial axis and lfs, the size estimate, then the sampling;
    // with a budget (--triangles N) the eps whose mesh has at most N triangles, closest to N.
    auto r = axisStages(mesh, p, run, axis);
    PyEpsSample out;
    if (triangles > 0) {
        EpsSamplingOptions o = epsSamplingOptions(p, r->surface->diameter());
        TriangleBudgetFit fit = run([&] {
            try {
                return fitTriangleBudget(*r->surface, *r->lfs, triangles, o, run.callback(), run.cancel());
            } catch (const InputError& e) {
                throw InputError(std::string("triangles: ") + e.what());
            }
        });
        out.probes = fit.probes;
        out.sampling = std::make_shared<const EpsSampling>(std::move(fit.sampling));
        out.result = r;
    } else {
        out.estimate = checkedEstimate(*r, p, a.force, run);
        p.epsSubTriangleLimit = a.force ? 0 : epsSubTriangleBudget(out.estimate);
        p.computeSampling = true;
        out.result = runPipelineOn(*mesh, p, run, r);
        out.sampling = out.result->eps;
    }
    out.mesh = std::move(mesh);
    return out;
}

const EpsSampling& samplingOf(const PyEpsSample& s) { return *s.sampling; }

py::array_t<double> samplePoints(const EpsSampling& e) {
    py::array_t<double> a = newVec3(e.samples.size());
    auto w = a.mutable_unchecked<2>();
    for (std::size_t i = 0; i < e.samples.size(); ++i)
        for (int c = 0; c < 3; ++c) w(py::ssize_t(i), c) = e.samples[i].p[c];
    return a;
}

template <class T, class Get>
py::array_t<T> sampleColumn(const EpsSampling& e, Get get) {
    py::array_t<T> a(std::vector<py::ssize_t>{py::ssize_t(e.samples.size())});
    auto w = a.template mutable_unchecked<1>();
    for (std::size_t i = 0; i < e.samples.size(); ++i) w(py::ssize_t(i)) = T(get(e.samples[i]));
    return a;
}

py::dict epsSummary(const PyEpsSample& s) {
    const EpsSampling& e = samplingOf(s);
    py::dict d;
    d["eps"] = e.eps;
    d["criterion"] = toString(e.criterion);
    d["samples"] = e.samples.size();
    d["triangles"] = e.triangles.size();
    d["max_depth"] = e.maxDepth;
    d["sub_triangles_tested"] = e.subTriangles;
    d["sub_triangles_discarded_thin"] = e.discarded;
    d["sub_triangles_at_depth_cap"] = e.depthCapped;
    d["singular_vertices"] = e.singularVertices;
    d["delta"] = e.singularRadius;
    d["sub_triangles_unproven_within_delta"] = e.unproven;
    if (s.estimate > 0) d["estimated_triangles"] = s.estimate;
    return d;
}

PyRemesh remeshSurface(std::shared_ptr<ControlMesh> mesh, double eps, double sizeScale, double facetAngle,
                       int domainLevel, int rounds, bool certify, double delta, const PipelineArgs& a,
                       const py::object& axis) {
    checkDelta(delta);
    checkEps(eps);
    if (!(facetAngle >= 1 && facetAngle <= 30)) throw InputError("facet_angle must be in [1, 30] degrees, got " + formatNumber(facetAngle));
    if (!(sizeScale >= 0 && sizeScale <= 10)) throw InputError("size_scale must be in [0, 10] (0: from eps), got " + formatNumber(sizeScale));
    if (domainLevel < 0 || domainLevel > 32) throw InputError("domain_level must be in [0, 32], got " + std::to_string(domainLevel));
    if (rounds < 1 || rounds > 20) throw InputError("rounds must be in [1, 20], got " + std::to_string(rounds));
    PipelineParams p = a.params(*mesh);
    p.eps = eps;
    p.delta = delta;
    Run run(a.progress, a.threads);
    // As `medialoop remesh` (CommandRemesh.cpp).
    PyRemesh out;
    out.result = axisStages(mesh, p, run, axis);
    const PipelineResult& r = *out.result;
    RemeshOptions& o = out.options;
    o.eps = eps;
    o.sizeScale = sizeScale;
    o.facetAngle = facetAngle;
    o.domainLevel = domainLevel;
    o.tolExp = p.tolExp;
    o.certify = certify;
    o.maxRounds = rounds;
    o.singularRadius = delta * r.surface->diameter();
    o.maxTriangles = a.force ? 0 : epsSubTriangleBudget(checkedEstimate(r, p, a.force, run));
    out.remesh = run([&] {
        std::shared_ptr<const PatchBvh> bvh = r.bvh;
        if (!bvh) bvh = std::make_shared<PatchBvh>(*r.surface, p.startLevel, run.callback(), run.cancel());
        return std::make_shared<const Remesh>(remeshLimitSurface(*bvh, *r.lfs, o, run.callback(), run.cancel()));
    });
    out.mesh = std::move(mesh);
    return out;
}

py::dict remeshSummary(const PyRemesh& s) {
    const Remesh& m = *s.remesh;
    py::dict d;
    d["size_scale"] = m.sizeScale;
    d["facet_angle_bound"] = s.options.facetAngle;
    d["domain_level"] = m.domainLevel;
    d["triangles"] = m.vertices.triangles.size();
    d["vertices"] = m.vertices.samples.size();
    d["min_angle_deg"] = m.quality.minAngleDeg;
    d["angle_q01_deg"] = m.quality.angleQ01;
    d["fraction_min_angle_at_least_25"] = m.quality.fractionAtLeast25;
    d["closed"] = m.quality.closed;
    d["manifold"] = m.quality.manifold;
    d["outward"] = m.quality.outward;
    d["self_intersecting"] = m.quality.selfIntersecting;
    d["max_projection_over_D"] = m.quality.maxProjection / s.result->surface->diameter();
    d["delta"] = m.singularRadius;
    return d;
}

py::object certificateDict(const PyRemesh& s) {
    if (!s.options.certify) return py::none();
    const EpsCertificate& c = s.remesh->certificate;
    py::list perRound;
    for (const RemeshRound& rr : s.remesh->rounds) {
        py::dict d;
        d["triangles"] = rr.triangles;
        d["violations"] = rr.violations;
        d["undecided"] = rr.undecided;
        perRound.append(d);
    }
    py::dict d;
    d["certified"] = c.certified();
    d["sub_patches_certified"] = c.subPatchesCertified;
    d["sub_patches_within_delta"] = c.subPatchesExcluded;
    d["violations"] = c.violations;
    d["undecided"] = c.undecided;
    d["evaluations"] = c.evaluations;
    d["rounds"] = perRound;
    return std::move(d);
}

}  // namespace

void bindSampling(py::module_& m) {
    py::class_<PyEpsSample>(m, "EpsSample", R"doc(
An eps-sampling of the limit surface and its triangulation (what `medialoop sample` writes):
every surface point p has a sample within eps lfs(p), outside the delta-disks around singular
extraordinary vertices.
)doc")
        .def_property_readonly("points", [](const PyEpsSample& s) { return samplePoints(samplingOf(s)); },
                               "(n, 3) float64 samples on the limit surface (eps_points.csv x, y, z).")
        .def_property_readonly("triangles", [](const PyEpsSample& s) { return viewTris(samplingOf(s).triangles, s.sampling); },
                               "(k, 3) int32 triangles over the samples, closed and outward (eps_mesh.obj).")
        .def_property_readonly("depth", [](const PyEpsSample& s) { return sampleColumn<int>(samplingOf(s), [](const EpsSample& e) { return e.depth; }); },
                               "(n,) int32 recursion depth at which each sample was introduced (control vertices: 0).")
        .def_property_readonly("lfs", [](const PyEpsSample& s) { return sampleColumn<double>(samplingOf(s), [](const EpsSample& e) { return e.lfs; }); },
                               "(n,) float64 lfs at each sample.")
        .def_property_readonly("patch", [](const PyEpsSample& s) { return sampleColumn<int>(samplingOf(s), [](const EpsSample& e) { return e.patch; }); },
                               "(n,) int32 patch (control face) of each sample.")
        .def_property_readonly(
            "uv",
            [](const PyEpsSample& s) {
                const EpsSampling& e = samplingOf(s);
                py::array_t<double> a(std::vector<py::ssize_t>{py::ssize_t(e.samples.size()), 2});
                auto w = a.mutable_unchecked<2>();
                for (std::size_t i = 0; i < e.samples.size(); ++i) {
                    w(py::ssize_t(i), 0) = e.samples[i].u;
                    w(py::ssize_t(i), 1) = e.samples[i].v;
                }
                return a;
            },
            "(n, 2) float64 (u, v) of each sample on its patch.")
        .def_property_readonly("summary", &epsSummary,
                               "dict: summary.json's 'sampling' entry (eps, criterion, samples, triangles, max_depth, ...).")
        .def_property_readonly("axis", [](const PyEpsSample& s) { return PyMedialAxis{s.mesh, s.result}; },
                               "The MedialAxis whose lfs the sampling used.")
        .def_property_readonly("budget_probes", [](const PyEpsSample& s) { return s.probes; },
                               "With triangles=N: the (eps, triangles) of every sampling the fit tried (summary.json's "
                               "triangle_budget.bisection); else empty.")
        .def_property_readonly(
            "parameters",
            [](const PyEpsSample& s) {
                py::dict d = paramsDict(s.result->params);
                d["eps"] = s.sampling->eps;  // with a triangle budget: the fitted eps, as the CLI writes
                return d;
            },
            "dict of the parameters (summary.json's 'parameters').")
        .def_property_readonly("timings", [](const PyEpsSample& s) { return timingsDict(*s.result); },
                               "dict stage -> seconds of the stages this call computed.")
        .def("__repr__", [](const PyEpsSample& s) {
            return "<medialoop.EpsSample eps=" + formatNumber(samplingOf(s).eps) + ": " +
                   std::to_string(samplingOf(s).samples.size()) + " samples, " +
                   std::to_string(samplingOf(s).triangles.size()) + " triangles>";
        });

    m.def(
        "eps_sample",
        [](std::shared_ptr<ControlMesh> mesh, double eps, const std::string& criterion, double delta, long triangles, int level,
           int startLevel, int tolExp, const std::string& evaluator, const std::string& method, int approxLevel,
           int singularRings, const std::string& search, double lfsErrorTarget, double nearFocalAccuracy, bool cache,
           py::object cacheDir, bool force, py::object progress, int threads, py::object axis) {
            return epsSample(std::move(mesh), eps, criterion, delta, triangles,
                             PipelineArgs{level, startLevel, tolExp, evaluator, method, approxLevel, singularRings, search,
                                          lfsErrorTarget, nearFocalAccuracy, cache, std::move(cacheDir), force,
                                          std::move(progress), threads},
                             axis);
        },
        py::arg("mesh"), py::arg("eps") = 0.5, py::arg("criterion") = "tight", py::arg("delta") = 0.0,
        py::arg("triangles") = 0, MEDIALOOP_PIPELINE_ARGS, py::arg("axis") = py::none(),
        R"doc(eps_sample(mesh, eps=0.5, criterion='tight', delta=0.0, triangles=0, level=4, ..., axis=None) -> EpsSample

The eps-sampling of the limit surface and its triangulation (`medialoop sample`): each patch is
split until every sub-patch passes the criterion ('tight' or the seed's 'seed') against the lfs
of medial_axis(mesh, level, ...), which it computes first (or takes from axis=, a MedialAxis of
the same mesh and parameters). delta: radius, in units of D, of the unproven disks around
singular EVs (0: 1000 tau_mesh). triangles=N instead of eps: the eps whose mesh has at most N
triangles, closest to N (`sample --triangles N`). The other keywords are medial_axis's. Refused (ValueError)
when the estimated size is above 2e6 triangles unless force=True.)doc");

    py::class_<PyRemesh>(m, "Remesh", R"doc(
An lfs-aware restricted-Delaunay remesh of the limit surface (what `medialoop remesh` writes),
its shape checks and, with certify=True, its eps certificate.
)doc")
        .def_property_readonly(
            "points",
            [](const PyRemesh& s) { return samplePoints(s.remesh->vertices); },
            "(n, 3) float64 vertices, on the limit surface (remesh.obj).")
        .def_property_readonly("triangles", [](const PyRemesh& s) { return viewTris(s.remesh->vertices.triangles, s.remesh); },
                               "(k, 3) int32 triangles (remesh.obj).")
        .def_property_readonly("summary", &remeshSummary, "dict: summary.json's 'remesh' entry (without seconds).")
        .def_property_readonly("certificate", &certificateDict,
                               "dict: certified, violations, undecided, rounds, ... (None with certify=False).")
        .def_property_readonly("axis", [](const PyRemesh& s) { return PyMedialAxis{s.mesh, s.result}; },
                               "The MedialAxis whose lfs sized the facets.")
        .def("__repr__", [](const PyRemesh& s) {
            return "<medialoop.Remesh: " + std::to_string(s.remesh->vertices.samples.size()) + " vertices, " +
                   std::to_string(s.remesh->vertices.triangles.size()) + " triangles>";
        });

    m.def(
        "remesh",
        [](std::shared_ptr<ControlMesh> mesh, double eps, double sizeScale, double facetAngle, int domainLevel,
           int rounds, bool certify, double delta, int level, int startLevel, int tolExp, const std::string& evaluator,
           const std::string& method, int approxLevel, int singularRings, const std::string& search,
           double lfsErrorTarget, double nearFocalAccuracy, bool cache, py::object cacheDir, bool force,
           py::object progress, int threads, py::object axis) {
            return remeshSurface(std::move(mesh), eps, sizeScale, facetAngle, domainLevel, rounds, certify, delta,
                                 PipelineArgs{level, startLevel, tolExp, evaluator, method, approxLevel, singularRings,
                                              search, lfsErrorTarget, nearFocalAccuracy, cache, std::move(cacheDir),
                                              force, std::move(progress), threads},
                                 axis);
        },
        py::arg("mesh"), py::arg("eps") = 0.5, py::arg("size_scale") = 0.0, py::arg("facet_angle") = 25.0,
        py::arg("domain_level") = 0, py::arg("rounds") = 5, py::arg("certify") = true, py::arg("delta") = 0.0,
        MEDIALOOP_PIPELINE_ARGS, py::arg("axis") = py::none(),
        R"doc(remesh(mesh, eps=0.5, size_scale=0, facet_angle=25, domain_level=0, rounds=5, certify=True, delta=0.0, level=4, ..., axis=None) -> Remesh

lfs-aware restricted-Delaunay remeshing of the limit surface (`medialoop remesh`, CGAL Mesh_3):
facet size size_scale * lfs (0: 0.8 eps, or 0.9 eps / (1 + eps) without the certificate), facet
angles >= facet_angle degrees; with certify=True up to `rounds` rounds refine where the eps
certificate fails. The other keywords are medial_axis's.)doc");
}

}  // namespace medialoop::python
