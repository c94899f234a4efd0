#include "ComparisonSpec.h"

#include "RunParameters.h"

#include "medialoop/base/Errors.h"
#include "medialoop/base/Parameters.h"

#include <cstdlib>
#include <sstream>

namespace explorer {

using namespace medialoop;

namespace {

int parseInt(const std::string& value, const IntRange& range) {
    char* end = nullptr;
    const long x = std::strtol(value.c_str(), &end, 10);
    if (value.empty() || !end || *end != 0)
        throw InputError("'" + value + "' is not an integer");
    if (!range.contains(int(x)) || x != long(int(x)))
        throw InputError(std::string(range.what) + " must be in [" +
                         std::to_string(range.lo) + ", " + std::to_string(range.hi) + "], got " + value);
    return int(x);
}

double parseEps(const std::string& value) {
    char* end = nullptr;
    const double x = std::strtod(value.c_str(), &end);
    if (value.empty() || !end || *end != 0 || !validEps(x))
        throw InputError("must be a number in (0, 1], got '" + value + "'");
    return x;
}

// "A | B" when the two differ.
template <class T, class F>
void addDifference(std::string& out, const char* name, const T& a, const T& b, F text) {
    if (a == b) return;
    out += (out.empty() ? "" : ", ") + std::string(name) + text(a) + " | " + text(b);
}

}  // namespace

ComparisonSpec parseComparisonSpec(const std::string& text) {
    ComparisonSpec s;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        if (item.empty()) continue;
        const auto eq = item.find('=');
        if (eq == std::string::npos)
            throw InputError("--compare-with: '" + item + "' is not KEY=VALUE (keys: level, evaluator, approx-level, "
                             "method, eps, criterion)");
        const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
        try {
            if (key == "level")
                s.level = parseInt(value, kFootLevel);
            else if (key == "approx-level")
                s.approxLevel = parseInt(value, kApproxLevel);
            else if (key == "evaluator")
                s.evaluator = LimitSurface::parseEvaluator(value);
            else if (key == "method")
                s.method = parseMedialMethod(value);
            else if (key == "eps")
                s.eps = parseEps(value);
            else if (key == "criterion")
                s.criterion = parseEpsCriterion(value);
            else
                throw InputError("unknown key (keys: level, evaluator, approx-level, method, eps, criterion)");
        } catch (const InputError& e) {
            throw InputError("--compare-with " + key + ": " + e.what());
        }
    }
    return s;
}

std::string toString(const ComparisonSpec& s) {
    std::string out;
    auto add = [&out](const std::string& kv) { out += (out.empty() ? "" : ",") + kv; };
    if (s.level) add("level=" + std::to_string(*s.level));
    if (s.evaluator) add(std::string("evaluator=") + LimitSurface::toString(*s.evaluator));
    if (s.approxLevel) add("approx-level=" + std::to_string(*s.approxLevel));
    if (s.method) add(std::string("method=") + toString(*s.method));
    if (s.eps) add("eps=" + formatNumber(*s.eps));
    if (s.criterion) add(std::string("criterion=") + toString(*s.criterion));
    return out;
}

PipelineParams comparisonParams(const PipelineParams& a, const ComparisonSpec& spec, bool sampling) {
    PipelineParams p = a;
    if (spec.empty()) {
        p.evaluator = a.evaluator == LimitSurface::Evaluator::Exact ? LimitSurface::Evaluator::Bfr
                                                                    : LimitSurface::Evaluator::Exact;
    }
    if (spec.level) p.level = *spec.level;
    if (spec.evaluator) p.evaluator = *spec.evaluator;
    if (spec.approxLevel) p.approxLevelSmooth = *spec.approxLevel;
    if (spec.method) p.method = *spec.method;
    if (spec.eps) p.eps = *spec.eps;
    if (spec.criterion) p.criterion = *spec.criterion;
    p.computeSampling = a.computeSampling && (sampling || spec.changesSampling());
    p.computeRates = false;
    return p;
}

std::string describeDifference(const PipelineParams& a, const PipelineParams& b) {
    std::string out;
    auto num = [](int x) { return std::to_string(x); };
    addDifference(out, "l = ", a.level, b.level, num);
    addDifference(out, "", a.evaluator, b.evaluator, [](LimitSurface::Evaluator e) { return std::string(LimitSurface::toString(e)); });
    addDifference(out, "a = ", a.approxLevelSmooth, b.approxLevelSmooth, num);
    addDifference(out, "", a.method, b.method, [](MedialMethod m) { return std::string(toString(m)); });
    if (a.computeSampling && b.computeSampling) {
        addDifference(out, "eps = ", a.eps, b.eps, [](double e) { return formatNumber(e); });
        addDifference(out, "", a.criterion, b.criterion, [](EpsCriterion c) { return std::string(toString(c)); });
    }
    addDifference(out, "rings = ", a.singularRings, b.singularRings, num);
    addDifference(out, "l' = ", a.startLevel, b.startLevel, num);
    addDifference(out, "m = ", a.tolExp, b.tolExp, num);
    return out.empty() ? "same parameters" : out;
}

std::string describeRun(const PipelineParams& p) {
    std::string s = "l = " + std::to_string(p.level) + ", " + LimitSurface::toString(p.evaluator);
    if (p.evaluator == LimitSurface::Evaluator::Bfr) s += ", a = " + std::to_string(p.approxLevelSmooth);
    s += std::string(", ") + toString(p.method);
    if (p.computeSampling) s += ", eps = " + formatNumber(p.eps) + " " + toString(p.criterion);
    return s;
}

bool isComparisonOf(const PipelineParams& a, const PipelineParams& b) {
    PipelineParams x = b;  // B with A's values in everything a spec may change
    x.level = a.level;
    x.evaluator = a.evaluator;
    x.approxLevelSmooth = a.approxLevelSmooth;
    x.method = a.method;
    x.eps = a.eps;
    x.criterion = a.criterion;
    x.computeSampling = a.computeSampling;
    x.computeRates = a.computeRates;
    x.computeMedialMesh = a.computeMedialMesh;
    x.medialMeshSpheres = a.medialMeshSpheres;
    return sameRun(a, x) && a.meshPath == b.meshPath && a.displayLevel == b.displayLevel;
}

}  // namespace explorer
