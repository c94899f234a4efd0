#include "medialoop/medial/PowerShape.h"
#include "medial/IndexedRegularTriangulation.h"

#include <algorithm>
#include <array>
#include <map>

namespace medialoop {
namespace {
using cgal::Kernel;
using Regular = cgal::IndexedRegularTriangulation;

enum Label : unsigned char { kInner = 1, kOuter = 2 };

struct Pole {
    Vec3 centre;
    double radius = 0;
    unsigned char label = 0;
};

// A Voronoi vertex is the pole of every sample whose cell it bounds, computed once per
// Delaunay cell (PointBaselines.cpp), so equal poles have bit-identical centres.
std::vector<Pole> distinctPoles(const MedialSpheres& poles) {
    std::vector<Pole> out;
    std::map<std::array<double, 3>, int> index;
    const std::size_t n = std::max(poles.inner.size(), poles.outer.size());
    for (std::size_t i = 0; i < n; ++i)
        for (const auto& [side, label] : {std::pair{&poles.inner, kInner}, std::pair{&poles.outer, kOuter}}) {
            if (i >= side->size() || (*side)[i].status == SphereStatus::Unbounded) continue;
            const MedialSphere& m = (*side)[i];
            const auto [it, inserted] = index.try_emplace({m.centre.x(), m.centre.y(), m.centre.z()}, int(out.size()));
            if (inserted) out.push_back({m.centre, m.radius, 0});
            out[std::size_t(it->second)].label |= label;
        }
    return out;
}

MedialSoup soupOf(const std::vector<Pole>& pole, const std::vector<char>& isVertex, unsigned char label,
                  std::vector<Tri> facets) {
    MedialSoup s;
    std::vector<int> soupIndex(pole.size(), -1);
    for (std::size_t i = 0; i < pole.size(); ++i)
        if (isVertex[i] && pole[i].label == label) {
            soupIndex[i] = int(s.points.size());
            s.points.push_back(pole[i].centre);
            s.radii.push_back(pole[i].radius);
        }
    for (Tri& t : facets) {
        for (int& v : t) v = soupIndex[std::size_t(v)];
        std::sort(t.begin(), t.end());
    }
    std::sort(facets.begin(), facets.end());
    s.triangles = std::move(facets);
    return s;
}

}  // namespace

MedialAxis powerShape(const MedialSpheres& poles, PowerShapeStatistics* statistics, const ProgressCallback& progress,
                      const CancelToken* cancel) {
    const std::vector<Pole> pole = distinctPoles(poles);
    StageProgress stage("power shape", long(pole.size()) + 1, progress, cancel);
    std::vector<std::pair<Regular::Weighted_point, int>> weighted;
    weighted.reserve(pole.size());
    for (std::size_t i = 0; i < pole.size(); ++i)
        weighted.emplace_back(Regular::Weighted_point(cgal::toPoint(pole[i].centre), pole[i].radius * pole[i].radius),
                              int(i));
    const Regular rt(weighted.begin(), weighted.end());  // spatial sort inside: deterministic
    stage.step(long(pole.size()));

    std::vector<char> isVertex(pole.size(), 0);
    for (auto v = rt.finite_vertices_begin(); v != rt.finite_vertices_end(); ++v) isVertex[std::size_t(v->info())] = 1;
    std::vector<Tri> inner, outer;
    int mixed = 0;
    for (auto f = rt.finite_facets_begin(); f != rt.finite_facets_end(); ++f) {
        Tri t{};
        unsigned char all = kInner | kOuter, any = 0;
        for (int k = 0, j = 0; k < 4; ++k) {
            if (k == f->second) continue;
            const int p = f->first->vertex(k)->info();
            t[std::size_t(j++)] = p;
            all &= pole[std::size_t(p)].label;
            any |= pole[std::size_t(p)].label;
        }
        if (all == kInner && any == kInner) inner.push_back(t);
        else if (all == kOuter && any == kOuter) outer.push_back(t);
        else ++mixed;
    }
    stage.step();
    stage.finish();
    if (statistics) {
        *statistics = {};
        statistics->poles = int(pole.size());
        statistics->hiddenPoles = int(std::count(isVertex.begin(), isVertex.end(), 0));
        for (const Pole& p : pole) statistics->ambiguousPoles += p.label == (kInner | kOuter);
        statistics->mixedFacets = mixed;
    }
    return {soupOf(pole, isVertex, kInner, std::move(inner)), soupOf(pole, isVertex, kOuter, std::move(outer))};
}

}  // namespace medialoop
