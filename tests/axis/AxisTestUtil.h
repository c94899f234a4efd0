#pragma once
// Shared set-up for the medial-axis tests: running the stages on a mesh, and brute-force
// references (dense tessellations, kd-tree nearest neighbours) independent of the search.
#include "medialoop/medial/LfsOracle.h"
#include "medialoop/mesh/MeshValidation.h"
#include "medialoop/mesh/ShapeGenerators.h"
#include "medialoop/surface/PatchBvh.h"
#include "medialoop/surface/Tessellation.h"
#include "support/TestFiles.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>

#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <utility>

namespace axistest {
using namespace medialoop;

using mltest::asset;

struct AxisRun {
    std::unique_ptr<LimitSurface> surface;
    std::unique_ptr<PatchBvh> bvh;
    Tessellation foot;
    MedialSpheres spheres;
    MedialAxis axis;
    std::unique_ptr<LfsOracle> lfs;
};

inline AxisRun runAxis(const TriMesh& mesh, int level, MedialSphereOptions o = {},
                       const LimitSurface::Options& surface = {}) {
    AxisRun r;
    r.surface = std::make_unique<LimitSurface>(mesh, surface);
    r.bvh = std::make_unique<PatchBvh>(*r.surface, o.startLevel);
    r.foot = tessellate(*r.surface, level);
    r.spheres = computeMedialSpheres(*r.surface, *r.bvh, r.foot, o);
    r.axis = buildMedialAxis(r.foot, r.spheres);
    r.lfs = std::make_unique<LfsOracle>(r.axis);
    return r;
}

// A bundled mesh by name (assets/NAME.off), or "torus" / "torus24x12": the 24 x 12 torus
// R = 3, r = 1.
inline TriMesh namedShape(const std::string& name) {
    if (name == "torus" || name == "torus24x12") return makeTorus(3, 1, 24, 12);
    return loadControlMesh(asset(name + ".off")).mesh;
}

// runAxis(namedShape(NAME), LEVEL), computed once per test program and then shared.
inline const AxisRun& sharedAxis(const std::string& name, int level) {
    static std::map<std::pair<std::string, int>, AxisRun> runs;
    auto it = runs.find({name, level});
    if (it == runs.end()) it = runs.emplace(std::make_pair(name, level), runAxis(namedShape(name), level)).first;
    return it->second;
}

// The icosphere's vertices on a sphere of radius R about C (radially jittered by ~1e-11 R so
// that no five samples are exactly cospherical), with exact outward normals.
inline Tessellation sphereSamples(const Vec3& c, double R) {
    const TriMesh ico = makeIcosphere(3);
    Tessellation t;
    t.triangles = ico.faces;
    for (std::size_t i = 0; i < ico.points.size(); ++i) {
        const Vec3 n = ico.points[i].normalized();
        SurfaceSample s;
        s.geom.p = c + R * (1 + 1e-11 * std::sin(37.0 * double(i))) * n;
        // Tangents whose cross product points along n.
        const Vec3 a = std::abs(n.x()) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
        s.geom.du = n.cross(a).normalized();
        s.geom.dv = n.cross(s.geom.du);
        s.geom.duu = s.geom.duv = s.geom.dvv = Vec3::Zero();
        t.vertices.push_back(s);
    }
    return t;
}

// Nearest-neighbour queries over a point set (CGAL kd-tree).
class PointIndex {
    using K = CGAL::Exact_predicates_inexact_constructions_kernel;
    using Traits = CGAL::Search_traits_3<K>;
    using Search = CGAL::Orthogonal_k_neighbor_search<Traits>;
public:
    explicit PointIndex(const std::vector<Vec3>& pts) {
        for (const Vec3& p : pts) pts_.emplace_back(p.x(), p.y(), p.z());
        tree_ = std::make_unique<Search::Tree>(pts_.begin(), pts_.end());
        tree_->build();
    }
    double nearestDistance(const Vec3& q) const {
        Search s(*tree_, K::Point_3(q.x(), q.y(), q.z()), 1);
        return std::sqrt(s.begin()->second);
    }
private:
    std::vector<K::Point_3> pts_;
    std::unique_ptr<Search::Tree> tree_;
};

// Principal curvature bending towards D, from the derivatives (written independently of core).
inline double maxCurvature(const SurfacePoint& sp, const Vec3& d) {
    const double E = sp.du.dot(sp.du), F = sp.du.dot(sp.dv), G = sp.dv.dot(sp.dv);
    const double L = sp.duu.dot(d), M = sp.duv.dot(d), N = sp.dvv.dot(d);
    // det(II - k I) = 0: (EG - F^2) k^2 - (EN + GL - 2FM) k + (LN - M^2) = 0
    const double a = E * G - F * F, b = -(E * N + G * L - 2 * F * M), c = L * N - M * M;
    const double disc = std::max(0.0, b * b - 4 * a * c);
    return (-b + std::sqrt(disc)) / (2 * a);
}

}  // namespace axistest
