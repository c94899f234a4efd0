#pragma once
// lfs(exact) - lfs(Bfr) per display-tessellation vertex, from a run with each evaluator: the
// surface layer's difference map. Display tessellations of one control mesh at one level list
// the same (patch, u, v) in the same order whatever the evaluator (Tessellation.h's canonical
// order), so the two displayLfs arrays line up vertex by vertex; this checks it.
#include "medialoop/pipeline/Pipeline.h"

#include <string>
#include <vector>

namespace explorer {

struct LfsDifference {
    std::vector<float> perVertex;  // lfs(exact) - lfs(Bfr), in units of D; empty if unavailable
    float maxAbs = 0;              // largest |difference|: the symmetric colour range
    int positive = 0, negative = 0;  // vertices where exact is larger / smaller (beyond round-off)
    std::string why;               // why there is none ("no comparison run", ...)
};

// A and B: the two runs (either order); null B gives an empty difference with a reason.
LfsDifference lfsDifference(const medialoop::PipelineResult& a, const medialoop::PipelineResult* b);

}  // namespace explorer
