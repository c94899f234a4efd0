#include "surface/BfrEvaluator.h"
#include "medialoop/base/Errors.h"
#include "mesh/LoopTopology.h"

#include <opensubdiv/bfr/refinerSurfaceFactory.h>
#include <opensubdiv/bfr/surface.h>
#include <opensubdiv/bfr/surfaceFactoryCache.h>

#include <algorithm>
#include <array>
#include <mutex>

namespace medialoop {
namespace {
using namespace OpenSubdiv;

// Bfr's own threaded cache template over std::mutex, so that worker threads can share
// one factory and its irregular-patch cache (seed ch. 4.4).
using ThreadedCache = Bfr::SurfaceFactoryCacheThreaded<std::mutex, std::lock_guard<std::mutex>,
                                                       std::lock_guard<std::mutex>>;
using ThreadedFactory = Bfr::RefinerSurfaceFactory<ThreadedCache>;

// OpenSubdiv 3.5 (Far::internal::EvaluatePatchBasis) scales the second derivatives of a
// rotated triangular sub-patch by -4^depth instead of 4^depth, so they come out negated.
// Bfr's irregular Loop patches contain such sub-patches: the middle child of a refined
// triangle. This replays Bfr's quadtree search (PatchTree::searchQuadtree, same tie-breaks)
// for a closed, crease-free mesh, where refinement continues only in the corner child at
// an extraordinary corner, down to DEPTH, and every middle child is a regular leaf.
// (tests/test_loop_surface.cpp checks second derivatives against finite differences.)
bool inRotatedSubPatch(std::array<bool, 3> extraordinary, int depth, double u, double v) {
    double median = 0.5;
    for (int d = 1; d <= depth; ++d, median *= 0.5) {
        int q = 0;
        if (u >= median) {
            u -= median;
            q = 1;
        } else if (v >= median) {
            v -= median;
            q = 2;
        } else if (u + v >= median) {
            return true;
        }
        if (!extraordinary[q]) return false;
        extraordinary = {false, false, false};  // the child's other corners are new, regular vertices
        extraordinary[q] = true;
    }
    return false;
}

class BfrEvaluator final : public PatchEvaluator {
public:
    BfrEvaluator(const TriMesh& control, int approxLevelSmooth, int approxLevelSharp)
        : approxLevelSmooth_(approxLevelSmooth), refiner_(makeLoopRefiner(control)) {
        Bfr::SurfaceFactory::Options fopts;
        fopts.SetApproxLevelSmooth(approxLevelSmooth);
        // Bfr caps the smooth level at the sharp one (Far's secondary adaptive level cannot exceed
        // the primary), so a sharp level below the smooth one would silently lower the smooth depth.
        fopts.SetApproxLevelSharp(std::max(approxLevelSharp, approxLevelSmooth));
        factory_ = std::make_unique<ThreadedFactory>(*refiner_, fopts);
        const int nv = int(control.points.size()), K = int(control.faces.size());
        meshPoints_.resize(3 * nv);
        for (int i = 0; i < nv; ++i)
            for (int c = 0; c < 3; ++c) meshPoints_[3 * i + c] = control.points[i][c];
        surfaces_.resize(K);
        patchPoints_.resize(K);
        rotatedFix_.resize(K);
    }

    void preparePatch(int k, PatchInfo& info) override {
        Bfr::Surface<double>& s = surfaces_[k];
        if (!factory_->InitVertexSurface(k, &s) || !s.IsValid())
            throw InputError("OpenSubdiv cannot build a limit patch for face " + std::to_string(k));
        // Bfr writes the patch points straight into INFO (Vec3 is three packed doubles), which
        // stays in place for the evaluator's life: one copy of them, not two.
        static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");
        info.patchPoints.resize(s.GetNumPatchPoints());
        s.PreparePatchPoints(meshPoints_.data(), 3, info.patchPoints.front().data(), 3);
        patchPoints_[k] = info.patchPoints.front().data();
        info.regular = s.IsRegular();
        info.controlVertices.resize(s.GetNumControlPoints());
        s.GetControlPointIndices(info.controlVertices.data());
        rotatedFix_[k] = {!info.regular, info.cornerExtraordinary};
    }

    SurfacePoint evaluate(int patch, double u, double v) const override {
        SurfacePoint r;
        const double uv[2] = {u, v};
        surfaces_[patch].Evaluate(uv, patchPoints_[patch], 3, r.p.data(), r.du.data(), r.dv.data(),
                                  r.duu.data(), r.duv.data(), r.dvv.data());
        const RotatedFix& fix = rotatedFix_[patch];
        if (fix.irregular && inRotatedSubPatch(fix.extraordinary, approxLevelSmooth_, u, v)) {
            r.duu = -r.duu;
            r.duv = -r.duv;
            r.dvv = -r.dvv;
        }
        return r;
    }

    Vec3 position(int patch, double u, double v) const override {
        Vec3 p;
        const double uv[2] = {u, v};
        surfaces_[patch].Evaluate(uv, patchPoints_[patch], 3, p.data());
        return p;
    }

private:
    struct RotatedFix {
        bool irregular = false;
        std::array<bool, 3> extraordinary{};
    };
    int approxLevelSmooth_;
    std::unique_ptr<Far::TopologyRefiner> refiner_;
    std::unique_ptr<ThreadedFactory> factory_;
    std::vector<double> meshPoints_;
    std::vector<Bfr::Surface<double>> surfaces_;
    std::vector<const double*> patchPoints_;  // into PatchInfo::patchPoints, flat xyz as Bfr wants
    std::vector<RotatedFix> rotatedFix_;
};

}  // namespace

std::unique_ptr<PatchEvaluator> makeBfrEvaluator(const TriMesh& control, int approxLevelSmooth, int approxLevelSharp) {
    return std::make_unique<BfrEvaluator>(control, approxLevelSmooth, approxLevelSharp);
}

}  // namespace medialoop
