#pragma once
// What the binding files share: the Python-side control mesh, running a core stage with the
// GIL released (progress callback, KeyboardInterrupt, threads=), and NumPy views of core's
// results. The module holds no geometry: every number comes from core's public API.
#include "medialoop/base/Errors.h"
#include "medialoop/base/Progress.h"
#include "medialoop/mesh/MeshValidation.h"
#include "medialoop/pipeline/Pipeline.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <functional>
#include <map>
#include <optional>
#include <type_traits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace medialoop::python {

namespace py = pybind11;

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using IntArray = py::array_t<long long, py::array::c_style | py::array::forcecast>;

// A validated control mesh and, per (evaluator, Bfr level), its limit surface as a first
// pipeline stage (load, limit surface, self-intersection check), so that every later call on
// the same mesh starts from it the way the explorer's reruns do.
struct ControlMesh {
    std::shared_ptr<const ValidatedMesh> mesh;
    std::string source;  // the file, or "<arrays>": PipelineParams::meshPath of its runs
    std::map<std::pair<int, int>, std::shared_ptr<const PipelineResult>> prepared;
};

// One call into core: releases the GIL around the work, limits TBB to THREADS workers
// (0: all cores, like -j), and hands core a progress callback that re-acquires the GIL, calls
// the Python callback (stage, fraction) if any and checks for signals (Ctrl-C). A Python
// exception there (KeyboardInterrupt, or one the callback raises) cancels the running stage;
// rethrow() raises it once core has stopped.
class Run {
public:
    Run(py::object progress, int threads);
    ~Run();
    Run(const Run&) = delete;
    Run& operator=(const Run&) = delete;
    const ProgressCallback& callback() const { return callback_; }
    const CancelToken* cancel() const { return &cancel_; }
    // Runs FN with the GIL released and the thread limit in place; then raises the Python
    // exception that cancelled it (or arrived during it), else FN's own exception.
    template <class F>
    auto operator()(F&& fn) {
        using R = decltype(fn());
        if constexpr (std::is_void_v<R>) {
            call([&] { fn(); });
        } else {
            std::optional<R> out;
            call([&] { out.emplace(fn()); });
            return std::move(*out);
        }
    }
    // Raises the Python exception that cancelled the stage, if any.
    void rethrow();

private:
    void call(const std::function<void()>& fn);
    void report(const std::string& stage, double fraction);
    py::object progress_;
    int threads_;
    CancelToken cancel_;
    ProgressCallback callback_;
    std::unique_ptr<py::error_already_set> error_;
};

// The pipeline for PARAMS on MESH, from MESH's prepared surface or PREVIOUS (a result of the
// same mesh whose stages are reused where their inputs match). Raises like the CLI: the
// stage's one-line message as ValueError, KeyboardInterrupt when cancelled.
std::shared_ptr<const PipelineResult> runPipelineOn(ControlMesh& mesh, PipelineParams params, Run& run,
                                                    std::shared_ptr<const PipelineResult> previous = nullptr);

// Parameters every pipeline function takes, parsed from their Python names.
PipelineParams pipelineParams(const ControlMesh& mesh, int level, int startLevel, int tolExp, const std::string& evaluator,
                              const std::string& method, int approxLevel, int singularRings, const std::string& search,
                              double lfsErrorTarget, double nearFocalAccuracy, bool cache, const py::object& cacheDir,
                              bool force);

// Read-only NumPy views into memory OWNER keeps alive (no copy).
py::array viewVec3(const std::vector<Vec3>& v, const std::shared_ptr<const void>& owner);
py::array viewTris(const std::vector<Tri>& v, const std::shared_ptr<const void>& owner);
py::array viewDoubles(const std::vector<double>& v, const std::shared_ptr<const void>& owner);
// Fresh (n, 3) float64 / (n,) arrays.
py::array_t<double> newVec3(std::size_t n);

// (n, 3) float64 points from any array-like; ValueError naming WHAT otherwise.
std::vector<Vec3> toPoints(const DoubleArray& a, const char* what);

py::dict statisticsDict(const MeshStatistics& s);
py::list extraordinaryByValence(const TriMesh& mesh);
py::dict paramsDict(const PipelineParams& p);
py::dict timingsDict(const PipelineResult& r);
py::object lfsErrorDict(const PipelineResult& r);

void bindMesh(py::module_& m);
void bindSurface(py::module_& m);
void bindAxis(py::module_& m);
void bindSampling(py::module_& m);
void bindMedialMesh(py::module_& m);  // after bindAxis: a method of MedialAxis

}  // namespace medialoop::python
