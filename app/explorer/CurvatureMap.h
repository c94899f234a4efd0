#pragma once
// The surface layer's curvature colourings: one of core's curvatures per display vertex
// (PipelineResult::displayCurvature, from the evaluator's derivatives) made dimensionless by
// the mesh's diameter D (Gaussian times D^2, the others times D), with a symmetric default
// range and the map onto the diverging colours, linear or signed-log.
#include "medialoop/surface/SurfaceCurvature.h"

#include <string>
#include <vector>

namespace explorer {

enum class CurvatureKind { Gaussian, Mean, Min, Max };
const char* curvatureLabel(CurvatureKind k);  // "Gaussian curvature K D^2", ...

struct CurvatureField {
    std::vector<float> perVertex;  // dimensionless, 0 where the curvature is not defined
    std::vector<bool> valid;
    float range = 1.0f;  // default: the 95th percentile of |value| (singular EVs, unbounded, would take it all)
    float maxAbs = 0.0f;
    int positive = 0, negative = 0, undefined = 0;
};

CurvatureField curvatureField(const std::vector<medialoop::SurfaceCurvature>& c, CurvatureKind kind, double diameter);

// Position of X in [-1, 1] on the symmetric RANGE: linear, or with LOG signed-logarithmic
// over kLogDecades decades below RANGE, so that the small curvatures away from the features
// keep a visible tint of their sign.
constexpr float kLogDecades = 3.0f;
float curvatureFraction(float x, float range, bool log);
// The inverse, for the legend's labels.
float curvatureAtFraction(float t, float range, bool log);

}  // namespace explorer
