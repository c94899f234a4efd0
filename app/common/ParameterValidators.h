#pragma once
// CLI11 validators over core's parameter ranges (base/Parameters.h), shared by the command
// line tool and the explorer: the bounds come from core, the message names the flag.
#include "medialoop/base/Parameters.h"

#include <CLI/CLI.hpp>

namespace medialoop::cli {

CLI::Validator rangeOf(const IntRange& r);
CLI::Validator epsRange();
// A real number in [LO, HI]; unlike CLI::Range it refuses NaN (which compares false both ways).
CLI::Validator finiteRange(double lo, double hi);
// A number > 0 (POSITIVE) or >= 0: CLI11's own validators quote the largest double in full
// (309 digits) when they refuse a value.
CLI::Validator positiveNumber();
CLI::Validator nonNegativeNumber();

// --evaluator bfr|exact: Bfr (OpenSubdiv, Gregory end caps near extraordinary vertices, depth
// --approx-level) or the exact Loop limit surface.
void addEvaluatorOption(CLI::App* sub, std::string& evaluator);

// --criterion seed|tight: when a sub-patch of the eps-sampling is done (EpsSampling.h's
// EpsCriterion; docs/EPS_CRITERION.md).
void addCriterionOption(CLI::App* sub, std::string& criterion);

// --method smooth|poles|shrinking-points|power-shape: how the medial spheres and the MA soups
// are found (pipeline/Pipeline.h's MedialMethod; medial/PointBaselines.h, medial/PowerShape.h).
void addMethodOption(CLI::App* sub, std::string& method);

// --lfs-error-target and --near-focal-accuracy: how far the computed lfs may exceed the true
// one (medial/LfsRefinement.h, medial/NearFootBound.h; issue 21). Both on by default.
void addLfsAccuracyOptions(CLI::App* sub, double& lfsErrorTarget, double& nearFocalAccuracy);

}  // namespace medialoop::cli
