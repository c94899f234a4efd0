#include "medialoop/surface/LimitSurface.h"
#include "base/CgalKernel.h"
#include "medialoop/base/Errors.h"
#include "medialoop/base/Parameters.h"
#include "surface/BfrEvaluator.h"
#include "surface/ExactLoopEvaluator.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <tbb/parallel_for.h>

namespace medialoop {
namespace {
using cgal::Kernel;

std::vector<Tri> convexHullTriangles(const std::vector<Vec3>& pts) {
    std::vector<Kernel::Point_3> cp;
    cp.reserve(pts.size());
    for (const Vec3& p : pts) cp.emplace_back(p.x(), p.y(), p.z());
    CGAL::Surface_mesh<Kernel::Point_3> hull;
    CGAL::convex_hull_3(cp.begin(), cp.end(), hull);
    // Map hull vertices back to patch-point indices by position (hull points are copies).
    std::vector<int> toInput(hull.number_of_vertices(), -1);
    for (auto v : hull.vertices()) {
        const auto& hp = hull.point(v);
        for (std::size_t i = 0; i < cp.size(); ++i)
            if (cp[i] == hp) {
                toInput[v.idx()] = int(i);
                break;
            }
    }
    std::vector<Tri> tris;
    for (auto f : hull.faces()) {
        std::vector<int> poly;
        for (auto v : CGAL::vertices_around_face(hull.halfedge(f), hull)) poly.push_back(toInput[v.idx()]);
        for (std::size_t i = 1; i + 1 < poly.size(); ++i) tris.push_back({poly[0], poly[i], poly[i + 1]});
    }
    return tris;
}

}  // namespace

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
        if (options.computeHulls) info.hullTriangles = convexHullTriangles(info.patchPoints);
        stage.step();
    });
    stage.finish();
}

void LimitSurface::evaluate(int patch, const std::vector<Vec2>& uv, std::vector<SurfacePoint>& out) const {
    out.resize(uv.size());
    for (std::size_t i = 0; i < uv.size(); ++i) out[i] = evaluate(patch, uv[i].x(), uv[i].y());
}

}  // namespace medialoop
