#pragma once
// What the comparison run B changes of the shown run A (issue 14, side by side): any of the
// level l, the evaluator, Bfr's approximation level, the medial method, eps and the eps
// criterion. Nothing set is the spike inspector's comparison: the other evaluator. A and B
// share the control mesh and the display tessellation, so their display lfs lines up vertex by
// vertex (LfsDifference.h) and both can be drawn from one camera.
#include "medialoop/pipeline/Pipeline.h"

#include <optional>
#include <string>

namespace explorer {

struct ComparisonSpec {
    std::optional<int> level;
    std::optional<medialoop::LimitSurface::Evaluator> evaluator;
    std::optional<int> approxLevel;
    std::optional<medialoop::MedialMethod> method;
    std::optional<double> eps;
    std::optional<medialoop::EpsCriterion> criterion;

    bool empty() const { return !level && !evaluator && !approxLevel && !method && !eps && !criterion; }
    // B's eps-sampling differs from A's: B then runs the sampling too.
    bool changesSampling() const { return eps || criterion; }
};

// "level=6,method=poles" (keys level, evaluator, approx-level, method, eps, criterion; the
// values as the matching command-line options take them); "" is the empty spec. Throws
// medialoop::InputError naming the bad item.
ComparisonSpec parseComparisonSpec(const std::string& text);
std::string toString(const ComparisonSpec& spec);  // parseComparisonSpec's format

// A's parameters with SPEC applied; an empty SPEC switches the evaluator. B draws its own
// eps-sampled mesh only when SAMPLING (side by side) or SPEC changes the sampling, and computes
// no tessellation rates (shown for the main run only).
medialoop::PipelineParams comparisonParams(const medialoop::PipelineParams& a, const ComparisonSpec& spec,
                                           bool sampling);

// The parameters in which A and B differ, as "l = 8 | 6, bfr | exact" (A's value first);
// "same parameters" when none does. Threads, cache and display settings are not compared.
std::string describeDifference(const medialoop::PipelineParams& a, const medialoop::PipelineParams& b);
// One run's label for its half of the side-by-side view: "l = 8, bfr, a = 6, smooth, eps = 0.5".
std::string describeRun(const medialoop::PipelineParams& p);

// B is a comparison run of A: the same control mesh file and display level, and every
// parameter the pipeline reads equal except those SPEC may change.
bool isComparisonOf(const medialoop::PipelineParams& a, const medialoop::PipelineParams& b);

}  // namespace explorer
