#pragma once
// Refusals before long computations: the eps-sampling's estimated size (sampling/
// EpsSizeEstimate.h), a --triangles budget and an analysis tessellation, each against
// kEpsTriangleLimit, with one line that gives the estimate and names --force.
#include "medialoop/pipeline/Pipeline.h"

#include <string>

namespace medialoop::cli {

// The estimated triangle count of the eps-sampling of R (its lfs stage done) at EPS; throws
// InputError "--eps 1e-06 would need ~3.2e+09 triangles (limit 2e+06); use --force to run
// anyway" above the limit unless FORCE.
double checkEpsSamplingSize(const PipelineResult& r, double eps, bool force);

// Throws InputError "FLAG VALUE would need ~COUNT WHAT (limit ...); use --force ..." when COUNT
// is above the limit, unless FORCE.
void checkCountLimit(const std::string& flag, const std::string& value, double count, const char* what, bool force);

// The same for a foot-point LEVEL of the control mesh at MESHPATH (a study's largest level,
// checked before its first run rather than when it comes to that level).
void checkFootLevelSize(const std::string& meshPath, const std::string& flag, int level, bool force);

}  // namespace medialoop::cli
