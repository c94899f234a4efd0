#include "medialoop/LimitSurface.h"
#include "medialoop/Errors.h"
#include "LoopTopology.h"

#include <opensubdiv/bfr/refinerSurfaceFactory.h>
#include <opensubdiv/bfr/surface.h>
#include <opensubdiv/bfr/surfaceFactoryCache.h>
#include <opensubdiv/far/topologyDescriptor.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <tbb/parallel_for.h>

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
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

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

}  // namespace

Vec3 SurfacePoint::normal() const {
    Vec3 n = du.cross(dv);
    double len = n.norm();
    return len > 0 ? Vec3(n / len) : Vec3::Zero();
}

struct LimitSurface::Impl {
    std::unique_ptr<Far::TopologyRefiner> refiner;
    std::unique_ptr<ThreadedFactory> factory;
    std::vector<Bfr::Surface<double>> surfaces;
    std::vector<std::vector<double>> patchPoints;  // flat xyz, as Bfr::Surface::Evaluate wants
};

LimitSurface::~LimitSurface() = default;

LimitSurface::LimitSurface(const TriMesh& control, const Options& options, const ProgressCallback& progress,
                           const CancelToken* cancel)
    : control_(control), options_(options), impl_(std::make_unique<Impl>()) {
    if (options.approxLevelSmooth < 1 || options.approxLevelSmooth > 10)
        throw InputError("approximation level must be in [1, 10], got " + std::to_string(options.approxLevelSmooth));
    diameter_ = boundingBoxDiameter(control.points);
    impl_->refiner = makeLoopRefiner(control);
    Bfr::SurfaceFactory::Options fopts;
    fopts.SetApproxLevelSmooth(options.approxLevelSmooth);
    // Bfr caps the smooth level at the sharp one (Far's secondary adaptive level cannot exceed
    // the primary), so a sharp level below the smooth one would silently lower the smooth depth.
    fopts.SetApproxLevelSharp(std::max(options.approxLevelSharp, options.approxLevelSmooth));
    impl_->factory = std::make_unique<ThreadedFactory>(*impl_->refiner, fopts);

    const int K = int(control.faces.size());
    const int nv = int(control.points.size());
    std::vector<int> valence(nv, 0);
    for (const Tri& f : control.faces)
        for (int v : f) ++valence[v];
    std::vector<double> meshPoints(3 * nv);
    for (int i = 0; i < nv; ++i)
        for (int c = 0; c < 3; ++c) meshPoints[3 * i + c] = control.points[i][c];

    impl_->surfaces.resize(K);
    impl_->patchPoints.resize(K);
    patches_.resize(K);
    StageProgress stage("limit surface", K, progress, cancel);
    tbb::parallel_for(0, K, [&](int k) {
        Bfr::Surface<double>& s = impl_->surfaces[k];
        if (!impl_->factory->InitVertexSurface(k, &s) || !s.IsValid())
            throw InputError("OpenSubdiv cannot build a limit patch for face " + std::to_string(k));
        auto& pp = impl_->patchPoints[k];
        pp.resize(3 * s.GetNumPatchPoints());
        s.PreparePatchPoints(meshPoints.data(), 3, pp.data(), 3);

        PatchInfo& info = patches_[k];
        info.regular = s.IsRegular();
        for (int i = 0; i < 3; ++i) {
            info.cornerVertex[i] = control.faces[k][i];
            info.cornerValence[i] = valence[control.faces[k][i]];
            info.cornerExtraordinary[i] = info.cornerValence[i] != 6;
        }
        info.controlVertices.resize(s.GetNumControlPoints());
        s.GetControlPointIndices(info.controlVertices.data());
        info.patchPoints.resize(s.GetNumPatchPoints());
        for (int i = 0; i < s.GetNumPatchPoints(); ++i)
            info.patchPoints[i] = Vec3(pp[3 * i], pp[3 * i + 1], pp[3 * i + 2]);
        if (options.computeHulls) info.hullTriangles = convexHullTriangles(info.patchPoints);
        stage.step();
    });
    stage.finish();
}

SurfacePoint LimitSurface::evaluate(int patch, double u, double v) const {
    SurfacePoint r;
    const double uv[2] = {u, v};
    impl_->surfaces[patch].Evaluate(uv, impl_->patchPoints[patch].data(), 3, r.p.data(), r.du.data(), r.dv.data(),
                                    r.duu.data(), r.duv.data(), r.dvv.data());
    const PatchInfo& info = patches_[patch];
    if (!info.regular && inRotatedSubPatch(info.cornerExtraordinary, options_.approxLevelSmooth, u, v)) {
        r.duu = -r.duu;
        r.duv = -r.duv;
        r.dvv = -r.dvv;
    }
    return r;
}

Vec3 LimitSurface::position(int patch, double u, double v) const {
    Vec3 p;
    const double uv[2] = {u, v};
    impl_->surfaces[patch].Evaluate(uv, impl_->patchPoints[patch].data(), 3, p.data());
    return p;
}

void LimitSurface::evaluate(int patch, const std::vector<Vec2>& uv, std::vector<SurfacePoint>& out) const {
    out.resize(uv.size());
    for (std::size_t i = 0; i < uv.size(); ++i) out[i] = evaluate(patch, uv[i].x(), uv[i].y());
}

}  // namespace medialoop
