#include "medialoop/medial/SliceDiscs.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace medialoop {

namespace {

double meanEdgeLength(const Tessellation& foot) {
    double sum = 0;
    std::size_t n = 0;
    for (const Tri& t : foot.triangles)
        for (int k = 0; k < 3; ++k) {
            sum += (foot.vertices[std::size_t(t[std::size_t(k)])].geom.p -
                    foot.vertices[std::size_t(t[std::size_t((k + 1) % 3)])].geom.p)
                       .norm();
            ++n;
        }
    return n ? sum / double(n) : 0.0;
}

std::optional<SectionCircle> cut(const std::vector<MedialSphere>& side, std::size_t v, const Plane& plane) {
    if (v >= side.size()) return std::nullopt;
    const MedialSphere& s = side[v];
    if (s.status == SphereStatus::Unbounded || !(s.radius > 0)) return std::nullopt;
    return sectionSphere(s.centre, s.radius, plane);
}

}  // namespace

double defaultSliceBand(const Tessellation& foot) { return 0.5 * meanEdgeLength(foot); }

SliceDisc sliceDiscAt(const Tessellation& foot, const MedialSpheres& spheres, const Plane& plane, int v) {
    SliceDisc d;
    if (v < 0 || std::size_t(v) >= foot.vertices.size()) return d;
    d.footVertex = v;
    d.foot = foot.vertices[std::size_t(v)].geom.p;
    d.inner = cut(spheres.inner, std::size_t(v), plane);
    d.outer = cut(spheres.outer, std::size_t(v), plane);
    return d;
}

std::vector<SliceDisc> sliceDiscs(const Tessellation& foot, const MedialSpheres& spheres, const Plane& plane,
                                  const SliceDiscOptions& options) {
    const double band = options.band > 0 ? options.band : defaultSliceBand(foot);
    std::vector<int> candidates;
    int nearest = -1;
    double nearestDistance = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < foot.vertices.size(); ++i) {
        const double d = std::abs(plane.distance(foot.vertices[i].geom.p));
        if (d > band) continue;
        const SliceDisc disc = sliceDiscAt(foot, spheres, plane, int(i));
        if (!disc.inner && !disc.outer) continue;
        if (d < nearestDistance) nearestDistance = d, nearest = int(candidates.size());
        candidates.push_back(int(i));
    }
    std::vector<SliceDisc> out;
    if (candidates.empty() || options.maxCount <= 0) return out;
    // Farthest-point order: each next foot point is the candidate farthest from those taken.
    std::vector<double> gap(candidates.size(), std::numeric_limits<double>::infinity());
    int next = nearest;
    while (next >= 0 && int(out.size()) < options.maxCount) {
        out.push_back(sliceDiscAt(foot, spheres, plane, candidates[std::size_t(next)]));
        const Vec3& p = out.back().foot;
        next = -1;
        double best = 0;
        for (std::size_t c = 0; c < candidates.size(); ++c) {
            gap[c] = std::min(gap[c], (foot.vertices[std::size_t(candidates[c])].geom.p - p).norm());
            if (gap[c] > best) best = gap[c], next = int(c);
        }
    }
    return out;
}

}  // namespace medialoop
