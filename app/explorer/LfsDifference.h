#pragma once
// lfs(A) - lfs(B) per display-tessellation vertex, from the shown run A and the comparison run
// B (ComparisonSpec.h: another level, evaluator, approx level, method or eps): the surface
// layer's difference map. When only the evaluator differs it is lfs(exact) - lfs(Bfr), whichever
// run is shown, as the spike inspector always read it. Display tessellations of one control mesh at one level list
// the same (patch, u, v) in the same order whatever the evaluator (Tessellation.h's canonical
// order), so the two displayLfs arrays line up vertex by vertex; this checks it.
#include "medialoop/pipeline/Pipeline.h"

#include <string>
#include <vector>

namespace explorer {

struct LfsDifference {
    std::vector<float> perVertex;  // the difference, in units of D; empty if unavailable
    std::string minuend = "A", subtrahend = "B";  // "exact", "Bfr" when only the evaluator differs
    std::string differ;            // the runs' differing parameters (describeDifference)
    float maxAbs = 0;              // largest |difference|: the symmetric colour range
    int positive = 0, negative = 0;  // vertices where the minuend is larger / smaller (beyond round-off)
    std::string why;               // why there is none ("no comparison run", ...)
};

// A and B: the two runs (either order); null B gives an empty difference with a reason.
LfsDifference lfsDifference(const medialoop::PipelineResult& a, const medialoop::PipelineResult* b);

}  // namespace explorer
