#pragma once
// The two medial-axis triangle soups that inherit the foot-point tessellation's triangles
// (seed ch. 3.3), and the lfs oracle over them (Eq. 3.12).
#include "medialoop/MedialSpheres.h"

#include <memory>

namespace medialoop {

struct MedialSoup {
    std::vector<Vec3> points;     // medial points, one per foot point
    std::vector<double> radii;
    std::vector<Tri> triangles;   // triangles of the tessellation whose three spheres are bounded
    int droppedTriangles = 0;     // left out because a vertex is an unbounded sphere
};

struct MedialAxis {
    MedialSoup inner, outer;
};

MedialAxis buildMedialAxis(const Tessellation& foot, const MedialSpheres& spheres);

// lfs(q) ~ min distance to the inner and outer soups; thread-safe const queries.
class LfsOracle {
public:
    explicit LfsOracle(const MedialAxis& axis);
    ~LfsOracle();
    LfsOracle(const LfsOracle&) = delete;
    LfsOracle& operator=(const LfsOracle&) = delete;
    double lfs(const Vec3& q) const;
    std::vector<double> lfs(const std::vector<Vec3>& qs) const;  // parallel
    // Nearest medial point on either soup (for the explorer's readout).
    Vec3 nearestMedialPoint(const Vec3& q) const;
private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace medialoop
