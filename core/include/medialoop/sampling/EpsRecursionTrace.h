#pragma once
// A replay of one patch's eps-recursion (seed ch. 3.3, 3.4), step by step, for teaching: every
// sub-triangle of the patch's (u, v) domain in the order the sampling tested it, the test it
// passed or failed (the tight criterion's certified bound, the seed's enclosing ball with
// lfs(c) against 3 r / eps) and what became of it. Filled by the same code as
// computeEpsSampling (sampling/EpsSampling.cpp), which runs unchanged without a trace.
#include "medialoop/sampling/CoveringRadius.h"
#include "medialoop/sampling/EnclosingSphere.h"
#include "medialoop/sampling/EpsSampling.h"

#include <cstdint>
#include <vector>

namespace medialoop {

// What became of a tested sub-triangle; all but Split are leaves of the recursion, which
// together tile the patch's domain.
enum class EpsOutcome : std::uint8_t {
    Discarded,    // thinner than tau_mesh: not tested (not counted in subTriangles)
    CoveredTight, // accepted: the tight criterion's certified sup of d(p, corners) - eps lfs(p) < 0
    AcceptedSeed, // accepted: the seed's lfs(c) > 3 r / eps (Eq. 3.13)
    Unproven,     // failing, but within delta of a singular extraordinary vertex
    DepthCapped,  // failing at the maximal depth
    Split,        // failing: split 1-to-4, its four children follow (depth + 1)
};
const char* toString(EpsOutcome o);  // "discarded", "covered (tight)", ...
inline bool accepted(EpsOutcome o) { return o == EpsOutcome::CoveredTight || o == EpsOutcome::AcceptedSeed; }

struct EpsRecursionStep {
    Vec2 a = Vec2::Zero(), b = Vec2::Zero(), c = Vec2::Zero();  // (u, v) corners
    int depth = 0;
    EpsOutcome outcome = EpsOutcome::Split;
    // The tight criterion's test (criterion Tight, not discarded): the certified bounds on sup G,
    // G = d(p, corners) - eps lfs(p); covered when upper < 0 (upper = +inf: a sample or a cell
    // failed first).
    bool tightTested = false;
    CertifiedMax tight;
    // The seed's test (criterion Seed, or Tight when its own test failed): the enclosing ball
    // B(c, r), lfs(c), and the bound 3 r / eps it must exceed.
    bool seedTested = false;
    EnclosingSphere ball;
    double lfsCentre = 0;
    double seedBound = 0;
};

struct EpsRecursionTrace {
    int patch = 0;
    double eps = 0;
    EpsCriterion criterion = EpsCriterion::Tight;
    double tau = 0;    // tau_mesh
    double delta = 0;  // radius of the singular EVs' unproven disks
    std::vector<EpsRecursionStep> steps;  // in the sampling's (depth-first) order
    // Samples of the patch: its three corners and every split's three edge midpoints, each
    // once (what computeEpsSampling keeps of this patch, shared edges included).
    std::vector<Vec2> samples;
};

// The recursion of patch PATCH as computeEpsSampling(SURFACE, LFS, OPTIONS) runs it.
EpsRecursionTrace traceEpsRecursion(const LimitSurface& surface, const LfsOracle& lfs,
                                    const EpsSamplingOptions& options, int patch);

}  // namespace medialoop
