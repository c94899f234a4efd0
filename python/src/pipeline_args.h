#pragma once
// The keyword arguments every pipeline function (medial_axis, eps_sample, remesh) shares, and
// the Python objects of a pipeline result.
#include "bindings.h"

namespace medialoop::python {

struct PipelineArgs {
    int level = 4, startLevel = 16, tolExp = 6;
    std::string evaluator = "bfr", method = "smooth";
    int approxLevel = 6, singularRings = 6;
    std::string search = "shrinking";
    double lfsErrorTarget = 0.02, nearFocalAccuracy = 1e-3;
    bool cache = false;
    py::object cacheDir = py::none();
    bool force = false;
    py::object progress = py::none();
    int threads = 0;

    PipelineParams params(const ControlMesh& mesh) const {
        return pipelineParams(mesh, level, startLevel, tolExp, evaluator, method, approxLevel, singularRings, search,
                              lfsErrorTarget, nearFocalAccuracy, cache, cacheDir, force);
    }
};

// The py::arg list of PipelineArgs' fields, in order (after the function's own arguments).
#define MEDIALOOP_PIPELINE_ARGS                                                                                    \
    py::arg("level") = 4, py::arg("start_level") = 16, py::arg("tol_exp") = 6, py::arg("evaluator") = "bfr",       \
    py::arg("method") = "smooth", py::kw_only(), py::arg("approx_level") = 6, py::arg("singular_rings") = 6,       \
    py::arg("search") = "shrinking", py::arg("lfs_error_target") = 0.02, py::arg("near_focal_accuracy") = 1e-3,    \
    py::arg("cache") = false, py::arg("cache_dir") = py::none(), py::arg("force") = false,                         \
    py::arg("progress") = py::none(), py::arg("threads") = 0

// A pipeline result on a ControlMesh (medial_axis), and one side of its medial axis.
struct PyMedialAxis {
    std::shared_ptr<ControlMesh> mesh;
    std::shared_ptr<const PipelineResult> result;
};
struct PyMedialSide {
    std::shared_ptr<const PipelineResult> result;
    int side = -1;  // -1 inner, +1 outer
};

PyMedialAxis computeMedialAxis(std::shared_ptr<ControlMesh> mesh, const PipelineArgs& a);
py::dict axisSummary(const PyMedialAxis& ax);

}  // namespace medialoop::python
