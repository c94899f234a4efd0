#pragma once
// lfs(q) as the distance from q to the nearer medial-axis soup (seed Eq. 3.12), over CGAL
// AABB trees built up front so that concurrent queries only read.
#include "medialoop/medial/MedialAxis.h"

#include <memory>
#include <vector>

namespace medialoop {

// lfs(q) ~ min distance to the inner and outer soups; thread-safe const queries.
class LfsOracle {
public:
    explicit LfsOracle(const MedialAxis& axis);
    ~LfsOracle();
    LfsOracle(const LfsOracle&) = delete;
    LfsOracle& operator=(const LfsOracle&) = delete;
    double lfs(const Vec3& q) const;
    std::vector<double> lfs(const std::vector<Vec3>& qs) const;  // parallel
private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace medialoop
