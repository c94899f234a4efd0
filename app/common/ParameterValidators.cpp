#include "ParameterValidators.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace medialoop::cli {

CLI::Validator rangeOf(const IntRange& r) {
    return CLI::Validator(
        [r](std::string& in) -> std::string {
            int x = 0;
            if (!CLI::detail::lexical_cast(in, x) || !r.contains(x))
                return std::string(r.what) + " must be in [" + std::to_string(r.lo) + ", " + std::to_string(r.hi) +
                       "], got " + in;
            return {};
        },
        "INT in [" + std::to_string(r.lo) + ", " + std::to_string(r.hi) + "]");
}

CLI::Validator finiteRange(double lo, double hi) {
    auto text = [](double v) {
        char s[32];
        std::snprintf(s, sizeof s, "%g", v);
        return std::string(s);
    };
    const std::string range = "[" + text(lo) + ", " + text(hi) + "]";
    return CLI::Validator(
        [lo, hi, range](std::string& in) -> std::string {
            double x = 0;
            if (!CLI::detail::lexical_cast(in, x) || !(x >= lo && x <= hi))
                return "must be a number in " + range + ", got " + (in.size() > 40 ? in.substr(0, 37) + "..." : in);
            return {};
        },
        "FLOAT in " + range);
}

namespace {
CLI::Validator signCheck(bool zeroAllowed) {
    return CLI::Validator(
        [zeroAllowed](std::string& in) -> std::string {
            double x = 0;
            if (!CLI::detail::lexical_cast(in, x) || !std::isfinite(x) || x < 0 || (!zeroAllowed && x == 0))
                return std::string("must be a number ") + (zeroAllowed ? ">= 0" : "> 0") + ", got " +
                       (in.size() > 40 ? in.substr(0, 37) + "..." : in);
            return {};
        },
        zeroAllowed ? "NUMBER >= 0" : "NUMBER > 0");
}
}  // namespace

CLI::Validator positiveNumber() { return signCheck(false); }
CLI::Validator nonNegativeNumber() { return signCheck(true); }

CLI::Validator epsRange() {
    return CLI::Validator(
        [](std::string& in) -> std::string {
            double x = 0;
            if (!CLI::detail::lexical_cast(in, x) || !validEps(x)) return "eps must be in (0, 1], got " + in;
            return {};
        },
        "in (0, 1]");
}

void addEvaluatorOption(CLI::App* sub, std::string& evaluator) {
    sub->add_option("--evaluator", evaluator,
                    "Limit-surface evaluator: bfr (OpenSubdiv, Gregory end caps at extraordinary vertices) or exact "
                    "(Loop's limit surface everywhere)")
        ->check(CLI::IsMember({"bfr", "exact"}))
        ->capture_default_str();
}

void addLfsAccuracyOptions(CLI::App* sub, double& lfsErrorTarget, double& nearFocalAccuracy) {
    sub->add_option("--lfs-error-target", lfsErrorTarget,
                    "Estimate the relative lfs error eta (l vs l/2), refine the foot points where it exceeds this "
                    "target, and test eps against lfs / (1 + eta) (not at l = 1; 0: off)")
        ->check(finiteRange(0.0, 0.99))
        ->capture_default_str();
    sub->add_option("--near-focal-accuracy", nearFocalAccuracy,
                    "Relative accuracy of radii near focal points, from the surface next to the foot point "
                    "(0: off, the tau test alone)")
        ->check(finiteRange(0.0, 0.5))
        ->capture_default_str();
}

void addCriterionOption(CLI::App* sub, std::string& criterion) {
    sub->add_option("--criterion", criterion,
                    "When a sub-patch is eps-sampled: tight (sup of d(p, corners) - eps lfs(p) < 0, certified; "
                    "docs/EPS_CRITERION.md) or seed (the seed's lfs(c) > 3r/eps, Eq. 3.13)")
        ->check(CLI::IsMember({"seed", "tight"}))
        ->capture_default_str();
}

void addMethodOption(CLI::App* sub, std::string& method) {
    sub->add_option("--method", method,
                    "Medial spheres: smooth (this project: the limit surface's maximal empty tangent balls), or a "
                    "baseline on the same foot points: poles (Voronoi poles, as power crust), shrinking-points "
                    "(shrinking ball on the points, Ma et al. 2012) or power-shape (the poles, and as MA soups power "
                    "crust's regular triangulation of them, inner/outer triangles only)")
        ->check(CLI::IsMember({"smooth", "poles", "shrinking-points", "power-shape"}))
        ->capture_default_str();
}

}  // namespace medialoop::cli
