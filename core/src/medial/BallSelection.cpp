#include "medialoop/medial/BallSelection.h"

#include <algorithm>
#include <cmath>

namespace medialoop {

std::vector<int> coveringBallOrder(const std::vector<MedialSphere>& spheres, int maxCount) {
    std::vector<int> candidates;
    for (std::size_t i = 0; i < spheres.size(); ++i) {
        const MedialSphere& s = spheres[i];
        if (s.status == SphereStatus::Converged && s.radius > 0 && std::isfinite(s.radius) && s.centre.allFinite())
            candidates.push_back(int(i));
    }
    std::stable_sort(candidates.begin(), candidates.end(),
                     [&](int a, int b) { return spheres[std::size_t(a)].radius > spheres[std::size_t(b)].radius; });
    std::vector<int> order;
    const std::size_t limit = std::size_t(std::max(0, maxCount));
    order.reserve(std::min(limit, candidates.size()));
    std::vector<char> taken(spheres.size(), 0);
    // The taken balls' centres and squared (shrunk) radii, in the order taken: the first ones
    // are the largest and hold most centres, so the scan for a containing ball ends early.
    std::vector<Vec3> centres;
    std::vector<double> radii;
    for (const double shrink : {1.0, 0.5, 0.25, 0.0}) {
        std::vector<double> radius2;
        radius2.reserve(radii.size());
        for (double r : radii) radius2.push_back(shrink * shrink * r * r);
        for (int i : candidates) {
            if (order.size() >= limit) return order;
            if (taken[std::size_t(i)]) continue;
            const MedialSphere& s = spheres[std::size_t(i)];
            bool inside = false;
            for (std::size_t j = 0; j < centres.size() && !inside; ++j)
                inside = (s.centre - centres[j]).squaredNorm() < radius2[j];
            if (inside) continue;
            taken[std::size_t(i)] = 1;
            order.push_back(i);
            centres.push_back(s.centre);
            radii.push_back(s.radius);
            radius2.push_back(shrink * shrink * s.radius * s.radius);
        }
    }
    return order;
}

}  // namespace medialoop
