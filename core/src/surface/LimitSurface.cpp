#include "medialoop/surface/LimitSurface.h"
#include "medialoop/base/Errors.h"
#include "medialoop/base/Parameters.h"
#include "surface/BfrEvaluator.h"
#include "surface/ExactLoopEvaluator.h"

#include <tbb/parallel_for.h>

namespace medialoop {

Vec3 SurfacePoint::normal() const {
    Vec3 n = du.cross(dv);
    double len = n.norm();
    return len > 0 ? Vec3(n / len) : Vec3::Zero();
}

LimitSurface::~LimitSurface() = default;

LimitSurface::Evaluator LimitSurface::parseEvaluator(const std::string& name) {
    if (name == "bfr") return Evaluator::Bfr;
    if (name == "exact") return Evaluator::Exact;
    throw InputError("unknown limit-surface evaluator '" + name + "' (use bfr or exact)");
}

LimitSurface::LimitSurface(const TriMesh& control, const Options& options, const ProgressCallback& progress,
                           const CancelToken* cancel)
    : control_(control), options_(options) {
    checkRange(kApproxLevel, options.approxLevelSmooth);
    diameter_ = boundingBoxDiameter(control.points);
    evaluator_ = options.evaluator == Evaluator::Exact
                     ? makeExactLoopEvaluator(control)
                     : makeBfrEvaluator(control, options.approxLevelSmooth, options.approxLevelSharp);

    const int K = int(control.faces.size());
    const std::vector<int> valence = vertexValences(control);
    patches_.resize(K);
    StageProgress stage("limit surface", K, progress, cancel);
    tbb::parallel_for(0, K, [&](int k) {
        PatchInfo& info = patches_[k];
        for (int i = 0; i < 3; ++i) {
            info.cornerVertex[i] = control.faces[k][i];
            info.cornerValence[i] = valence[control.faces[k][i]];
            info.cornerExtraordinary[i] = info.cornerValence[i] != 6;
        }
        evaluator_->preparePatch(k, info);
        stage.step();
    });
    stage.finish();
}

void LimitSurface::evaluate(int patch, const std::vector<Vec2>& uv, std::vector<SurfacePoint>& out) const {
    out.resize(uv.size());
    for (std::size_t i = 0; i < uv.size(); ++i) out[i] = evaluate(patch, uv[i].x(), uv[i].y());
}

}  // namespace medialoop
