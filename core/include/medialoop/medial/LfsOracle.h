#pragma once
// lfs(q) as the distance from q to the nearer medial-axis soup (seed Eq. 3.12), over CGAL
// AABB trees built up front so that concurrent queries only read.
#include "medialoop/medial/MedialAxis.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace medialoop {

// Which soup sets lfs(q): the nearer one (ties go to the inner soup).
enum class LfsSide : std::int8_t { Inner = -1, Outer = 1 };

// lfs(q) ~ min distance to the inner and outer soups, divided by MARGIN (1 + eta, the stated
// relative error of the soups' lfs, medial/LfsRefinement.h): a sampling proven against it holds
// against any lfs within that error. Still a distance scaled by a constant, so (1/MARGIN)-
// Lipschitz, which is all the certificates assume. Thread-safe const queries.
class LfsOracle {
public:
    explicit LfsOracle(const MedialAxis& axis, double margin = 1);
    double margin() const;
    ~LfsOracle();
    LfsOracle(const LfsOracle&) = delete;
    LfsOracle& operator=(const LfsOracle&) = delete;
    double lfs(const Vec3& q) const;
    std::vector<double> lfs(const std::vector<Vec3>& qs) const;  // parallel
    // lfs(q) (the same value as lfs(q) above) and which soup is nearer, from the same two
    // distance queries; SIDE is resized to QS. Parallel.
    double lfs(const Vec3& q, LfsSide& side) const;
    std::vector<double> lfs(const std::vector<Vec3>& qs, std::vector<LfsSide>& side) const;
private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace medialoop
