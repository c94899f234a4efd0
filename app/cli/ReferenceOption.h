#pragma once
// --reference-points: the eps-condition and the computed lfs checked against the independent
// reference (sampling/ReferenceCheck.h), for every command that writes or reads a sampling.
#include "medialoop/pipeline/Pipeline.h"
#include "medialoop/sampling/ReferenceCheck.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <string>

namespace medialoop::cli {

void addReferenceOption(CLI::App* sub, long& points);

// The reference check of SAMPLES at EPS (outside the delta-disks of DELTA model units) and of
// R's lfs, as a summary.json entry; TEXT gets one line. POINTS = 0: null, no line.
nlohmann::json referenceCheckJson(const PipelineResult& r, long points, const std::vector<Vec3>& samples, double eps,
                                  double delta, std::string& text);

}  // namespace medialoop::cli
