#pragma once
// Internal: the PatchEvaluator over OpenSubdiv's Bfr API (a RefinerSurfaceFactory with
// Bfr's threaded cache, so worker threads share one factory; seed ch. 4.2, 4.4).
#include "medialoop/surface/PatchEvaluator.h"

#include <memory>

namespace medialoop {

// APPROX_LEVEL_SMOOTH / _SHARP: Bfr's refinement depths before a Gregory end cap.
std::unique_ptr<PatchEvaluator> makeBfrEvaluator(const TriMesh& control, int approxLevelSmooth, int approxLevelSharp);

}  // namespace medialoop
