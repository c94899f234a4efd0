// Running core from Python: GIL, progress, cancellation, threads; the pipeline's first stages
// on an in-memory control mesh; NumPy views; the summaries as dicts (the CLI's JSON keys).
#include "bindings.h"

#include "medialoop/base/Parameters.h"
#include "medialoop/mesh/ExtraordinaryVertices.h"
#include "medialoop/medial/LfsRefinement.h"
#include "medialoop/sampling/EpsSizeEstimate.h"
#include "medialoop/surface/SelfIntersection.h"

#include <tbb/global_control.h>

#include <exception>

namespace medialoop::python {

Run::Run(py::object progress, int threads) : progress_(std::move(progress)), threads_(threads) {
    if (threads_ < 0) throw InputError("threads must be >= 0 (0: all cores), got " + std::to_string(threads_));
    if (!progress_.is_none() && !PyCallable_Check(progress_.ptr()))
        throw InputError("progress must be a callable (stage, fraction) or None");
    callback_ = [this](const std::string& stage, double fraction) { report(stage, fraction); };
}

Run::~Run() = default;

void Run::report(const std::string& stage, double fraction) {
    // Called from core's worker threads and the calling thread alike, one at a time
    // (StageProgress serialises reports); signals are only seen on the main thread, which
    // takes part in every parallel loop.
    py::gil_scoped_acquire gil;
    if (error_) return;
    try {
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
        if (!progress_.is_none()) progress_(stage, fraction);
    } catch (py::error_already_set& e) {
        error_ = std::make_unique<py::error_already_set>(std::move(e));
        cancel_.cancel();
    }
}

void Run::call(const std::function<void()>& fn) {
    std::exception_ptr failure;
    {
        py::gil_scoped_release nogil;
        std::unique_ptr<tbb::global_control> limit;
        if (threads_ > 0)
            limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                          std::size_t(threads_));
        try {
            fn();
        } catch (...) {
            failure = std::current_exception();
        }
    }
    rethrow();
    if (failure) std::rethrow_exception(failure);
}

void Run::rethrow() {
    if (!error_) return;
    std::unique_ptr<py::error_already_set> e = std::move(error_);
    throw py::error_already_set(std::move(*e));
}

PipelineParams pipelineParams(const ControlMesh& mesh, int level, int startLevel, int tolExp, const std::string& evaluator,
                              const std::string& method, int approxLevel, int singularRings, const std::string& search,
                              double lfsErrorTarget, double nearFocalAccuracy, bool cache, const py::object& cacheDir,
                              bool force) {
    PipelineParams p;
    p.meshPath = mesh.source;
    p.level = level;
    p.startLevel = startLevel;
    p.tolExp = tolExp;
    p.evaluator = LimitSurface::parseEvaluator(evaluator);
    p.method = parseMedialMethod(method);
    p.approxLevelSmooth = approxLevel;
    p.singularRings = singularRings;
    if (search == "shrinking") p.search = RadiusSearch::ShrinkingBall;
    else if (search == "bisection") p.search = RadiusSearch::Bisection;
    else throw InputError("unknown radius search '" + search + "' (shrinking or bisection)");
    p.lfsErrorTarget = lfsErrorTarget;
    p.nearFocalAccuracy = nearFocalAccuracy;
    p.useCache = cache;
    if (!cacheDir.is_none()) p.cacheDir = py::str(cacheDir);
    // The CLI's size guard: refuse a foot level or an eps-sampling of more than 2e6 unless forced.
    p.maxFootPoints = force ? 0 : long(kEpsTriangleLimit);
    if (force) p.epsSubTriangleLimit = 0;
    p.computeSampling = false;
    return p;
}

std::shared_ptr<const PipelineResult> runPipelineOn(ControlMesh& mesh, PipelineParams params, Run& run,
                                                    std::shared_ptr<const PipelineResult> previous) {
    params.meshPath = mesh.source;
    if (!previous) {
        // The pipeline's first three stages (Pipeline.cpp: limit surface, self-intersection),
        // once per mesh and evaluator, on the mesh in memory.
        const std::pair<int, int> key{int(params.evaluator), params.approxLevelSmooth};
        auto& prepared = mesh.prepared[key];
        if (!prepared) {
            checkRange(kApproxLevel, params.approxLevelSmooth);
            auto stub = std::make_shared<PipelineResult>();
            stub->params = params;
            stub->mesh = mesh.mesh;
            run([&] {
                buildLimitSurface(*stub, params, run.callback(), run.cancel());
                checkLimitSurfaceSelfIntersections(*stub, run.cancel());
            });
            stub->finished = true;
            prepared = std::move(stub);
        }
        previous = prepared;
    }
    std::shared_ptr<const PipelineResult> r =
        run([&] { return runPipeline(params, previous, run.callback(), run.cancel()); });
    if (r->cancelled) throw Cancelled();  // no Python exception behind it: KeyboardInterrupt
    if (r->sizeLimitReached) throw InputError(r->error + "; pass force=True to run anyway");
    if (r->epsLimitReached) throw InputError("eps " + formatNumber(params.eps) + ": " + r->error);
    const std::string internal = "internal error: ";
    if (r->error.compare(0, internal.size(), internal) == 0) throw std::runtime_error(r->error);
    if (!r->error.empty()) throw InputError(r->error);
    return r;
}

namespace {

py::array readOnly(py::array a) {
    a.attr("flags").attr("writeable") = false;
    return a;
}

py::capsule keepAlive(const std::shared_ptr<const void>& owner) {
    return py::capsule(new std::shared_ptr<const void>(owner),
                       [](void* p) { delete static_cast<std::shared_ptr<const void>*>(p); });
}

}  // namespace

py::array viewVec3(const std::vector<Vec3>& v, const std::shared_ptr<const void>& owner) {
    static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");
    const std::vector<py::ssize_t> shape{py::ssize_t(v.size()), 3};
    return readOnly(py::array_t<double>(shape, {}, v.empty() ? nullptr : v.data()->data(), keepAlive(owner)));
}

py::array viewTris(const std::vector<Tri>& v, const std::shared_ptr<const void>& owner) {
    static_assert(sizeof(Tri) == 3 * sizeof(int), "Tri must be three packed ints");
    const std::vector<py::ssize_t> shape{py::ssize_t(v.size()), 3};
    return readOnly(py::array_t<int>(shape, {}, v.empty() ? nullptr : v.data()->data(), keepAlive(owner)));
}

py::array viewDoubles(const std::vector<double>& v, const std::shared_ptr<const void>& owner) {
    const std::vector<py::ssize_t> shape{py::ssize_t(v.size())};
    return readOnly(py::array_t<double>(shape, {}, v.data(), keepAlive(owner)));
}

py::array_t<double> newVec3(std::size_t n) { return py::array_t<double>(std::vector<py::ssize_t>{py::ssize_t(n), 3}); }

std::vector<Vec3> toPoints(const DoubleArray& a, const char* what) {
    if (a.ndim() != 2 || a.shape(1) != 3)
        throw InputError(std::string(what) + " must be an (n, 3) array, got shape " +
                         std::string(py::str(py::tuple(py::cast(std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim()))))));
    std::vector<Vec3> out(std::size_t(a.shape(0)));
    auto r = a.unchecked<2>();
    for (py::ssize_t i = 0; i < a.shape(0); ++i) out[std::size_t(i)] = Vec3(r(i, 0), r(i, 1), r(i, 2));
    return out;
}

py::dict statisticsDict(const MeshStatistics& s) {
    py::dict hist;
    for (auto [valence, n] : s.valenceHistogram) hist[py::str(std::to_string(valence))] = n;
    py::dict d;
    d["vertices"] = s.vertices;
    d["edges"] = s.edges;
    d["faces"] = s.faces;
    d["genus"] = s.genus;
    d["extraordinary_vertices"] = s.extraordinaryVertices;
    d["valence_histogram"] = hist;
    d["diameter"] = s.diameter;
    d["volume"] = s.signedVolume;
    return d;
}

py::list extraordinaryByValence(const TriMesh& mesh) {
    std::map<int, std::vector<ExtraordinaryVertex>> by;
    for (const ExtraordinaryVertex& ev : extraordinaryVertices(mesh)) by[ev.eigen.valence].push_back(ev);
    py::list out;
    for (const auto& [n, evs] : by) {
        const LoopEigenstructure& e = evs.front().eigen;
        std::vector<int> ids;
        for (const auto& ev : evs) ids.push_back(ev.vertex);
        py::dict d;
        d["valence"] = n;
        d["count"] = evs.size();
        d["lambda1"] = e.lambda1;
        d["mu"] = e.mu;
        d["nu"] = e.nu;
        d["alpha"] = e.alpha;
        d["curvature"] = e.boundedCurvature ? "bounded" : "unbounded";
        d["vertices"] = ids;
        out.append(d);
    }
    return out;
}

py::dict paramsDict(const PipelineParams& p) {
    py::dict d;
    d["level"] = p.level;
    d["singular_rings"] = p.singularRings;
    d["start_level"] = p.startLevel;
    d["tol_exp"] = p.tolExp;
    d["eps"] = p.eps;
    d["delta_over_D"] = p.delta;
    d["approx_level_smooth"] = p.approxLevelSmooth;
    d["criterion"] = toString(p.criterion);
    d["search"] = p.search == RadiusSearch::Bisection ? "bisection" : "shrinking";
    d["evaluator"] = LimitSurface::toString(p.evaluator);
    d["method"] = toString(p.method);
    d["near_focal_accuracy"] = p.nearFocalAccuracy;
    d["lfs_error_target"] = p.lfsErrorTarget;
    return d;
}

py::dict timingsDict(const PipelineResult& r) {
    py::dict d;
    for (const auto& [name, s] : r.timings) d[py::str(name)] = s;
    return d;
}

py::object lfsErrorDict(const PipelineResult& r) {
    if (!r.lfsRefinement) return py::none();
    const LfsRefinement& e = *r.lfsRefinement;
    long refined = 0;
    int finest = r.params.level;
    for (int l : e.patchLevel) {
        refined += l > r.params.level;
        finest = std::max(finest, l);
    }
    py::dict d;
    d["eta"] = e.eta;
    d["eta_uniform"] = e.etaBefore;
    d["target"] = r.params.lfsErrorTarget;
    d["rounds"] = e.rounds;
    d["patches_refined"] = refined;
    d["finest_level"] = finest;
    d["added_foot_points"] = e.addedFootPoints;
    d["points_estimated"] = e.pointsEstimated;
    return std::move(d);
}

}  // namespace medialoop::python
