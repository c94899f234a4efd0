#include "medialoop/sampling/EpsAnalysis.h"
#include "medialoop/mesh/ExtraordinaryVertices.h"
#include "medialoop/base/Parameters.h"
#include "medialoop/base/Errors.h"
#include "medialoop/surface/Tessellation.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace medialoop {

EpsAnalysis analyzeEpsSampling(const LimitSurface& surface, const EpsSampling& eps, const LfsOracle& lfs,
                               int analysisLevel, const ProgressCallback& progress, const CancelToken* cancel) {
    using K = CGAL::Exact_predicates_inexact_constructions_kernel;
    using Search = CGAL::Orthogonal_k_neighbor_search<CGAL::Search_traits_3<K>>;
    checkRange(kTessellationLevel, analysisLevel);
    EpsAnalysis a;
    a.analysisLevel = analysisLevel;
    const Tessellation t = tessellate(surface, analysisLevel, progress, cancel);
    for (const auto& v : t.vertices) a.points.push_back(v.geom.p);
    std::vector<K::Point_3> q;
    for (const auto& s : eps.samples) q.emplace_back(s.p.x(), s.p.y(), s.p.z());
    Search::Tree tree(q.begin(), q.end());
    tree.build();  // before the parallel queries, which only read
    const std::size_t n = a.points.size();
    a.distance.resize(n);
    a.lfs.resize(n);
    a.ratio.resize(n);
    StageProgress stage("analysis", long(n), progress, cancel);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
            const Vec3& p = a.points[i];
            Search s(tree, K::Point_3(p.x(), p.y(), p.z()), 1);
            a.distance[i] = std::sqrt(s.begin()->second);
            a.lfs[i] = lfs.lfs(p);
            a.ratio[i] = a.lfs[i] > 0 ? a.distance[i] / a.lfs[i] : std::numeric_limits<double>::infinity();
        }
        stage.step(long(r.size()));
    });
    stage.finish();
    // The tessellation's first vertices are the control vertices' limit points (Tessellation.h).
    std::vector<Vec3> singular;
    for (const ExtraordinaryVertex& ev : extraordinaryVertices(surface.controlMesh()))
        if (ev.singular()) singular.push_back(t.vertices[ev.vertex].geom.p);
    std::vector<bool>& excluded = a.excluded;
    excluded.assign(n, false);
    std::vector<double> sorted;
    sorted.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        for (const Vec3& p : singular)
            if ((a.points[i] - p).norm() < eps.singularRadius) excluded[i] = true;
        a.excludedWithinDelta += excluded[i];
        if (!excluded[i]) sorted.push_back(a.ratio[i]);
    }
    if (sorted.empty()) sorted.push_back(0.0);
    std::sort(sorted.begin(), sorted.end());
    const std::size_t m = sorted.size();
    auto quantile = [&](double f) { return sorted[std::min(m - 1, std::size_t(f * (m - 1) + 0.5))]; };
    a.maxRatio = sorted.back();
    a.q50 = quantile(0.5);
    a.q90 = quantile(0.9);
    a.q99 = quantile(0.99);
    for (std::size_t i = 0; i < n; ++i) a.violations += !excluded[i] && !(a.ratio[i] < eps.eps);
    a.violationFraction = double(a.violations) / double(n);
    return a;
}

double lfsRmse(const LfsOracle& a, const LfsOracle& b, const std::vector<Vec3>& probes, double D) {
    const std::vector<double> la = a.lfs(probes), lb = b.lfs(probes);
    double sum = 0;
    for (std::size_t i = 0; i < probes.size(); ++i) sum += std::pow((la[i] - lb[i]) / D, 2);
    return probes.empty() ? 0.0 : std::sqrt(sum / double(probes.size()));
}

}  // namespace medialoop
