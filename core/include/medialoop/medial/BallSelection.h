#pragma once
// A few inner medial balls whose union approximates the solid: the medial axis transform's
// defining property (the union of all inner maximal balls is the shape) shown with a handful
// of them (the explorer's "balls" layer).
#include "medialoop/medial/MedialSpheres.h"

#include <vector>

namespace medialoop {

// Indices into SPHERES (converged spheres of positive finite radius only), at most MAXCOUNT,
// in an order whose every prefix covers the solid well: greedy by decreasing radius (ties by
// index), a ball is taken when its centre lies outside every ball taken so far (a centre
// inside a taken ball marks a ball that adds little to the union). When a pass runs out of
// balls before MAXCOUNT, the next pass repeats the rule over the balls not yet taken with the
// taken balls shrunk to 1/2, then 1/4 of their radius; a last pass takes the rest by radius.
// Deterministic: the same spheres give the same order.
std::vector<int> coveringBallOrder(const std::vector<MedialSphere>& spheres, int maxCount);

}  // namespace medialoop
