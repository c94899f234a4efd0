#pragma once
// The smooth Loop limit surface of a control mesh, one patch per control face, evaluated
// by a PatchEvaluator (today OpenSubdiv's Bfr API, seed ch. 4.2). Construction is the only non-const step;
// every query afterwards is const and safe to call from many threads at once.
#include "medialoop/base/Progress.h"
#include "medialoop/base/TriMesh.h"
#include "medialoop/surface/PatchEvaluator.h"

#include <memory>
#include <vector>

namespace medialoop {

class LimitSurface {
public:
    // Bfr: OpenSubdiv (Gregory end caps within 2^-approxLevelSmooth of an extraordinary
    // vertex). Exact: Stam's exact evaluation there (ExactLoopEvaluator.h); ignores the levels.
    enum class Evaluator { Bfr, Exact };
    static const char* toString(Evaluator e) { return e == Evaluator::Exact ? "exact" : "bfr"; }
    // "bfr" or "exact"; throws InputError otherwise.
    static Evaluator parseEvaluator(const std::string& name);
    struct Options {
        Evaluator evaluator = Evaluator::Bfr;
        int approxLevelSmooth = 6;  // Bfr refinement depth before a Gregory end cap (seed ch. 4.2.2)
        int approxLevelSharp = 4;   // Bfr caps the smooth level at this one, so max(sharp, smooth) is passed
    };

    // CONTROL must be a validated closed manifold (see MeshValidation.h).
    LimitSurface(const TriMesh& control, const Options& options, const ProgressCallback& progress = {},
                 const CancelToken* cancel = nullptr);
    explicit LimitSurface(const TriMesh& control) : LimitSurface(control, Options{}) {}
    ~LimitSurface();
    LimitSurface(const LimitSurface&) = delete;
    LimitSurface& operator=(const LimitSurface&) = delete;

    int numPatches() const { return int(patches_.size()); }
    const TriMesh& controlMesh() const { return control_; }
    const Options& options() const { return options_; }
    const PatchInfo& patch(int k) const { return patches_[k]; }
    double diameter() const { return diameter_; }

    // (u, v) in the triangle T = {u, v >= 0, u + v <= 1}; corner i of the face is at
    // (0,0), (1,0), (0,1) for i = 0, 1, 2.
    SurfacePoint evaluate(int patch, double u, double v) const { return evaluator_->evaluate(patch, u, v); }
    Vec3 position(int patch, double u, double v) const { return evaluator_->position(patch, u, v); }
    void evaluate(int patch, const std::vector<Vec2>& uv, std::vector<SurfacePoint>& out) const;

private:
    TriMesh control_;
    Options options_;
    double diameter_ = 0.0;
    std::vector<PatchInfo> patches_;
    std::unique_ptr<PatchEvaluator> evaluator_;
};

}  // namespace medialoop
