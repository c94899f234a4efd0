#pragma once
// The medial discs of a plane section (the explorer's slice view): foot points close to the
// plane, thinned to a readable number, each with its inner and outer medial sphere cut by the
// plane. In the 2D figure they are the discs of the section's medial axis transform (exact
// where the surface normal lies in the plane, slightly smaller elsewhere).
#include "medialoop/base/PlaneSection.h"
#include "medialoop/medial/MedialSpheres.h"
#include "medialoop/surface/Tessellation.h"

#include <optional>
#include <vector>

namespace medialoop {

struct SliceDisc {
    int footVertex = -1;
    Vec3 foot = Vec3::Zero();
    std::optional<SectionCircle> inner, outer;  // none: sphere unbounded or not cut by the plane
};

struct SliceDiscOptions {
    // Foot points within BAND of the plane are candidates; <= 0: half the foot
    // tessellation's mean edge length (about one row of foot points).
    double band = 0;
    int maxCount = 24;  // after farthest-point thinning
};

// The default band: half the foot tessellation's mean edge length.
double defaultSliceBand(const Tessellation& foot);

// Candidates in farthest-point order from the one nearest the plane (so any prefix is spread
// over the whole section), at most MAXCOUNT, without those whose spheres both miss the plane.
std::vector<SliceDisc> sliceDiscs(const Tessellation& foot, const MedialSpheres& spheres, const Plane& plane,
                                  const SliceDiscOptions& options = {});

// The discs of foot vertex V (the picked one), wherever its foot point is.
SliceDisc sliceDiscAt(const Tessellation& foot, const MedialSpheres& spheres, const Plane& plane, int v);

}  // namespace medialoop
