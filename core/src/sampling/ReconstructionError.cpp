#include "medialoop/sampling/ReconstructionError.h"
#include "medialoop/mesh/MeshIO.h"
#include "medialoop/mesh/ExtraordinaryVertices.h"
#include "base/CgalTriangleTree.h"
#include "medialoop/base/Errors.h"

#include <CGAL/point_generators_3.h>

#include <boost/iterator/counting_iterator.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace medialoop {
namespace {
using cgal::Kernel;
using cgal::toPoint;
using cgal::toVec3;
using cgal::Triangle;
using cgal::TriangleTree;

// Kd-tree over a point array for nearest-point queries (const, thread-safe after build).
struct NearestPoint {
    std::vector<cgal::Point> points;
    cgal::IndexedTree tree;
    explicit NearestPoint(const std::vector<Vec3>& pts)
        : tree(boost::counting_iterator<std::size_t>(0), boost::counting_iterator<std::size_t>(pts.size()),
               cgal::IndexedTree::Splitter(), cgal::IndexedTraits(cgal::IndexedPointMap{&points})) {
        points.reserve(pts.size());
        for (const Vec3& p : pts) points.push_back(toPoint(p));
        tree.build();  // now: concurrent searches only read
    }
    double distance(const Vec3& q) const {
        cgal::IndexedSearch search(tree, toPoint(q), 1, 0, true,
                                   cgal::IndexedDistance(cgal::IndexedPointMap{&points}));
        return std::sqrt(search.begin()->second);
    }
};

DistanceStats summarise(std::vector<double> d) {
    DistanceStats s;
    double sum = 0, sum2 = 0;
    for (double x : d) {
        s.hausdorff = std::max(s.hausdorff, x);
        sum += x;
        sum2 += x * x;
    }
    if (!d.empty()) {
        s.mean = sum / double(d.size());
        s.rms = std::sqrt(sum2 / double(d.size()));
    }
    s.distances = std::move(d);
    return s;
}

}  // namespace

void checkCandidateNear(const TriMesh& candidate, const TriMesh& control) {
    if (control.points.empty()) return;
    Vec3 lo = control.points.front(), hi = lo;
    for (const Vec3& p : control.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const Vec3 centre = 0.5 * (lo + hi);
    const double D = (hi - lo).norm();
    for (std::size_t i = 0; i < candidate.points.size(); ++i) {
        const double d = (candidate.points[i] - centre).stableNorm();
        if (!(d <= 1e6 * D)) {
            char msg[160];
            std::snprintf(msg, sizeof msg, "candidate vertex %zu lies %.3g D from the control mesh (more than 1e6 D)", i + 1,
                          d / D);
            throw InputError(msg);
        }
    }
}

TriMesh readCandidateMesh(const std::string& path) {
    const PolygonSoup soup = readPolygonSoup(path);
    TriMesh m;
    m.points = soup.points;
    for (std::size_t i = 0; i < soup.polygons.size(); ++i) {
        const auto& p = soup.polygons[i];
        if (p.size() != 3)
            throw InputError(path + ": polygon " + std::to_string(i) + " has " + std::to_string(p.size()) +
                             " vertices; the candidate must be a triangle mesh");
        for (int v : p)
            if (v < 0 || std::size_t(v) >= m.points.size())
                throw InputError(path + ": polygon " + std::to_string(i) + " refers to vertex " + std::to_string(v) +
                                 " of " + std::to_string(m.points.size()));
        m.faces.push_back({p[0], p[1], p[2]});
    }
    return m;
}

ReconstructionError measureReconstructionError(const PatchBvh& bvh, const LfsOracle* lfs, const TriMesh& candidate,
                                               const ReconstructionErrorOptions& options,
                                               const ProgressCallback& progress, const CancelToken* cancel) {
    if (candidate.faces.empty()) throw InputError("candidate mesh has no triangles");
    for (const Vec3& p : candidate.points)
        if (!p.allFinite()) throw InputError("candidate mesh has a non-finite vertex coordinate");
    if (options.candidateSamples == 0) throw InputError("number of candidate samples must be positive");
    const LimitSurface& surface = bvh.surface();
    checkCandidateNear(candidate, surface.controlMesh());

    std::vector<Triangle> triangles;
    triangles.reserve(candidate.faces.size());
    double area = 0;
    for (const Tri& t : candidate.faces) {
        triangles.emplace_back(toPoint(candidate.points[std::size_t(t[0])]), toPoint(candidate.points[std::size_t(t[1])]),
                               toPoint(candidate.points[std::size_t(t[2])]));
        area += std::sqrt(triangles.back().squared_area());
    }
    if (!(area > 0)) throw InputError("candidate mesh has zero area");

    // The limit surface, sampled by a uniform tessellation: the reverse direction's points
    // and, through a kd-tree, an upper bound that keeps each closest-point search local.
    const Tessellation fine = tessellate(surface, options.surfaceLevel, {}, cancel);
    std::vector<Vec3> surfacePoints;
    surfacePoints.reserve(fine.vertices.size());
    for (const SurfaceSample& s : fine.vertices) surfacePoints.push_back(s.geom.p);
    const NearestPoint nearestSurfaceSample(surfacePoints);

    // Candidate -> surface: area samples (CGAL's generator, seeded: reproducible).
    std::vector<Vec3> samples;
    samples.reserve(options.candidateSamples);
    {
        // CGAL 5.5 draws the point inside the chosen triangle from the default random: seed it too.
        CGAL::Random random(options.seed);
        CGAL::get_default_random() = CGAL::Random(options.seed ^ 0x9e3779b9u);
        CGAL::Random_points_in_triangles_3<cgal::Point> generator(triangles, random);
        for (std::size_t i = 0; i < options.candidateSamples; ++i, ++generator) samples.push_back(toVec3(*generator));
    }
    const std::size_t n1 = samples.size(), n2 = surfacePoints.size();
    StageProgress stage("reconstruction error", long(n1 + n2), progress, cancel);
    ClosestPointOptions cpo;
    cpo.tauMesh = options.tauMesh;
    std::vector<double> toSurface(n1);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n1, 256), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
            const double bound = nearestSurfaceSample.distance(samples[i]);
            const SurfaceHit hit = bvh.nearest(samples[i], bound + 2 * options.tauMesh, cpo);
            toSurface[i] = hit.patch >= 0 ? hit.distance : bound;
        }
        stage.step(long(r.size()));
    });

    // Surface -> candidate, and the candidate's vertices as a sampling.
    TriangleTree tree(triangles.cbegin(), triangles.cend());
    tree.accelerate_distance_queries();
    const NearestPoint nearestVertex(candidate.points);
    std::vector<double> toCandidate(n2), ratio(n2, 0.0);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n2, 256), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
            toCandidate[i] = std::sqrt(tree.squared_distance(toPoint(surfacePoints[i])));
            if (lfs) {
                const double f = lfs->lfs(surfacePoints[i]);
                ratio[i] = f > 0 ? nearestVertex.distance(surfacePoints[i]) / f : 0.0;
            }
        }
        stage.step(long(r.size()));
    });
    stage.finish();

    ReconstructionError e;
    e.candidateToSurface = summarise(std::move(toSurface));
    e.surfaceToCandidate = summarise(std::move(toCandidate));
    if (lfs) {
        // The tessellation's first vertices are the control vertices' limit points (Tessellation.h).
        std::vector<Vec3> singular;
        for (const ExtraordinaryVertex& ev : extraordinaryVertices(surface.controlMesh()))
            if (ev.singular()) singular.push_back(fine.vertices[std::size_t(ev.vertex)].geom.p);
        std::size_t worst = n2;  // first of equals: deterministic
        for (std::size_t i = 0; i < n2; ++i) {
            bool within = false;
            for (const Vec3& c : singular) within = within || (surfacePoints[i] - c).norm() < options.singularRadius;
            if (within) {
                ++e.pointsWithinDelta;
                e.vertexEpsWithinDelta = std::max(e.vertexEpsWithinDelta, ratio[i]);
            } else if (worst == n2 || ratio[i] > ratio[worst]) {
                worst = i;
            }
        }
        if (worst < n2) {
            e.vertexEps = ratio[worst];
            for (int k = 0; k < 3; ++k) e.vertexEpsAt[k] = surfacePoints[worst][k];
        }
    }
    return e;
}

}  // namespace medialoop
