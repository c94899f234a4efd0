#include "medialoop/sampling/EpsSampling.h"
#include "medialoop/sampling/EpsRecursionTrace.h"
#include "medialoop/base/Parameters.h"
#include "medialoop/base/Geometry.h"
#include "medialoop/sampling/EnclosingSphere.h"
#include "medialoop/sampling/EpsTriangulation.h"
#include "medialoop/base/Errors.h"
#include "medialoop/mesh/ExtraordinaryVertices.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <set>
#include <string>

namespace medialoop {
namespace {

// (u, v) in exact dyadic integers: u = U / kScale. Midpoint splitting never leaves this grid
// below depth kMaxDepth, so shared edge samples match bit for bit on both sides.
constexpr int kMaxDepth = 24;
constexpr std::int64_t kScale = std::int64_t(1) << kMaxDepth;

struct Key {
    std::int64_t U, V;
    bool operator<(const Key& o) const { return U < o.U || (U == o.U && V < o.V); }
    bool operator==(const Key& o) const { return U == o.U && V == o.V; }
};

Vec2 toUV(const Key& k) { return Vec2(double(k.U) / kScale, double(k.V) / kScale); }

struct PatchSamples {
    std::map<Key, int> depth;  // every sample of the patch, with its depth
    long subTriangles = 0, discarded = 0, depthCapped = 0, unproven = 0;
    int maxDepth = 0;
};

double minHeight(const Vec3& a, const Vec3& b, const Vec3& c) {
    const double area2 = (b - a).cross(c - a).norm();
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    return longest > 0 ? area2 / longest : 0.0;
}

// TRACE (optional, the replay of EpsRecursionTrace.h) records what the recursion computes
// anyway; its only extra work is keeping the tight test's bounds.
// TESTED (optional) counts sub-triangles over all patches, against o.maxSubTriangles.
PatchSamples samplePatch(const LimitSurface& s, const LfsOracle& lfs, int patch, const EpsSamplingOptions& o,
                         double tau, double delta, int centreLevel, const CancelToken* cancel,
                         EpsRecursionTrace* trace = nullptr, std::atomic<long>* tested = nullptr) {
    PatchSamples out;
    const std::vector<Vec3> singular = singularCornerPoints(s, patch);
    auto withinDelta = [&](const Vec3& c, double r) {
        for (const Vec3& p : singular)
            if ((c - p).norm() + r <= delta) return true;
        return false;
    };
    // Corner positions of a sub-patch are evaluated here and, for edge samples, again by the
    // neighbour that owns them: a hair of slack covers the round-off between the two.
    CertifiedMaxOptions cover = o.cover;
    cover.pad = std::max(cover.pad, 1e-9 * s.diameter());
    struct Item { Key a, b, c; int depth; };
    const Key A{0, 0}, B{kScale, 0}, C{0, kScale};
    out.depth[A] = out.depth[B] = out.depth[C] = 0;
    std::vector<Item> work{{A, B, C, 0}};  // LIFO worklist (seed ch. 4.4)
    const int maxDepth = std::min(o.maxDepth, kMaxDepth);
    auto addSample = [&](const Key& k, int d) {
        auto [it, inserted] = out.depth.emplace(k, d);
        if (!inserted) it->second = std::min(it->second, d);
    };
    long steps = 0;
    while (!work.empty()) {
        if (cancel && (++steps & 63) == 0 && cancel->cancelled()) throw Cancelled();
        const Item t = work.back();
        work.pop_back();
        const Vec2 ua = toUV(t.a), ub = toUV(t.b), uc = toUV(t.c);
        EpsRecursionStep* step = nullptr;
        if (trace) {
            trace->steps.emplace_back();
            step = &trace->steps.back();
            step->a = ua, step->b = ub, step->c = uc, step->depth = t.depth;
        }
        auto outcome = [&](EpsOutcome e) {
            if (step) step->outcome = e;
        };
        const Vec3 pa = s.position(patch, ua.x(), ua.y()), pb = s.position(patch, ub.x(), ub.y()),
                   pc = s.position(patch, uc.x(), uc.y());
        if (minHeight(pa, pb, pc) < tau) {
            ++out.discarded;
            outcome(EpsOutcome::Discarded);
            continue;
        }
        ++out.subTriangles;
        if (tested && o.maxSubTriangles > 0 && tested->fetch_add(1, std::memory_order_relaxed) >= o.maxSubTriangles)
            throw EpsSamplingTooLarge(o.maxSubTriangles);
        // Tight: the certified cover (Eq. T) or, failing it, the seed's Eq. (3.13), so that the
        // tight criterion accepts every sub-patch the seed's accepts (never more samples).
        if (o.criterion == EpsCriterion::Tight) {
            if (step) step->tightTested = true;
            if (epsCovered(s, lfs, patch, ua, ub, uc, o.eps, cover, step ? &step->tight : nullptr)) {
                outcome(EpsOutcome::CoveredTight);
                continue;
            }
        }
        const EnclosingSphere ball = enclosingSphere(s, patch, ua, ub, uc, centreLevel, tau);
        const double lfsCentre = lfs.lfs(ball.centre);
        if (step) {
            step->seedTested = true;
            step->ball = ball;
            step->lfsCentre = lfsCentre;
            step->seedBound = 3 * ball.radius / o.eps;
        }
        if (lfsCentre > 3 * ball.radius / o.eps) {  // Eq. (3.13) holds
            outcome(EpsOutcome::AcceptedSeed);
            continue;
        }
        if (withinDelta(ball.centre, ball.radius)) {
            ++out.unproven;
            outcome(EpsOutcome::Unproven);
            continue;
        }
        if (t.depth >= maxDepth) {
            ++out.depthCapped;
            outcome(EpsOutcome::DepthCapped);
            continue;
        }
        outcome(EpsOutcome::Split);
        const Key ab{(t.a.U + t.b.U) / 2, (t.a.V + t.b.V) / 2}, bc{(t.b.U + t.c.U) / 2, (t.b.V + t.c.V) / 2},
            ca{(t.c.U + t.a.U) / 2, (t.c.V + t.a.V) / 2};
        const int d = t.depth + 1;
        addSample(ab, d);
        addSample(bc, d);
        addSample(ca, d);
        out.maxDepth = std::max(out.maxDepth, d);
        work.push_back({t.a, ab, ca, d});
        work.push_back({ab, t.b, bc, d});
        work.push_back({ca, bc, t.c, d});
        work.push_back({ab, bc, ca, d});
    }
    if (trace)
        for (const auto& [key, d] : out.depth) trace->samples.push_back(toUV(key));
    return out;
}

// Which edge of T (0: v = 0, 1: u + v = 1, 2: u = 0) a key lies on, and its fraction from
// corner j to corner j+1 in kScale units; -1 for interior points and corners.
int edgeOf(const Key& k, std::int64_t& frac) {
    const bool e0 = k.V == 0, e1 = k.U + k.V == kScale, e2 = k.U == 0;
    if ((e0 && e2) || (e0 && e1) || (e1 && e2)) return -1;
    if (e0) return frac = k.U, 0;
    if (e1) return frac = k.V, 1;
    if (e2) return frac = kScale - k.V, 2;
    return -1;
}

Key keyOnEdge(int j, std::int64_t frac) {
    if (j == 0) return {frac, 0};
    if (j == 1) return {kScale - frac, frac};
    return {0, kScale - frac};
}


}  // namespace

TriMesh EpsSampling::mesh() const {
    TriMesh m;
    for (const auto& s : samples) m.points.push_back(s.p);
    m.faces = triangles;
    return m;
}

EpsSamplingTooLarge::EpsSamplingTooLarge(long limit_)
    : InputError("the eps-sampling stopped at its limit of " + std::to_string(limit_) +
                 " sub-triangles: lfs comes near 0 on part of the surface"),
      limit(limit_) {}

const char* toString(EpsCriterion c) { return c == EpsCriterion::Seed ? "seed" : "tight"; }

EpsCriterion parseEpsCriterion(const std::string& name) {
    if (name == "seed") return EpsCriterion::Seed;
    if (name == "tight") return EpsCriterion::Tight;
    throw InputError("unknown eps criterion '" + name + "' (seed or tight)");
}

std::vector<Vec3> singularCornerPoints(const LimitSurface& s, int patch) {
    static const double cu[3] = {0, 1, 0}, cv[3] = {0, 0, 1};
    const PatchInfo& info = s.patch(patch);
    std::vector<Vec3> out;
    for (int i = 0; i < 3; ++i)
        if (info.cornerExtraordinary[i] && !loopEigenstructure(info.cornerValence[i]).boundedCurvature)
            out.push_back(s.position(patch, cu[i], cv[i]));
    return out;
}

const char* toString(EpsOutcome e) {
    switch (e) {
        case EpsOutcome::Discarded: return "discarded (thinner than tau)";
        case EpsOutcome::CoveredTight: return "accepted (tight: covered)";
        case EpsOutcome::AcceptedSeed: return "accepted (seed: lfs(c) > 3r/eps)";
        case EpsOutcome::Unproven: return "unproven (near a singular EV)";
        case EpsOutcome::DepthCapped: return "depth cap";
        case EpsOutcome::Split: return "split 1-to-4";
    }
    return "?";
}

EpsRecursionTrace traceEpsRecursion(const LimitSurface& s, const LfsOracle& lfs, const EpsSamplingOptions& o,
                                    int patch) {
    checkEps(o.eps);
    if (patch < 0 || patch >= s.numPatches())
        throw InputError("patch " + std::to_string(patch) + " is not a patch (" + std::to_string(s.numPatches()) +
                         " patches)");
    EpsRecursionTrace trace;
    trace.patch = patch;
    trace.eps = o.eps;
    trace.criterion = o.criterion;
    trace.tau = tauMesh(s.diameter(), o.tolExp);
    trace.delta = singularRadius(o, s.diameter());
    // The same call as computeEpsSampling's for this patch.
    samplePatch(s, lfs, patch, o, trace.tau, trace.delta, o.centreLevel, nullptr, &trace);
    return trace;
}

double singularRadius(const EpsSamplingOptions& o, double diameter) {
    return o.singularRadius > 0 ? o.singularRadius : 1000 * tauMesh(diameter, o.tolExp);
}

EpsSampling computeEpsSampling(const LimitSurface& s, const LfsOracle& lfs,
                               const EpsSamplingOptions& o, const ProgressCallback& progress,
                               const CancelToken* cancel) {
    checkEps(o.eps);
    const TriMesh& ctrl = s.controlMesh();
    const int K = s.numPatches();
    const double tau = tauMesh(s.diameter(), o.tolExp);
    const double delta = singularRadius(o, s.diameter());

    // 1. Adaptive splitting, one independent worklist per patch (gather/scatter).
    std::vector<PatchSamples> per(K);
    std::atomic<long> tested{0};
    {
        StageProgress stage("eps sampling", K, progress, cancel);
        tbb::parallel_for(0, K, [&](int k) {
            per[k] = samplePatch(s, lfs, k, o, tau, delta, o.centreLevel, cancel, nullptr, &tested);
            stage.step();
        });
        stage.finish();
    }

    if (cancel && cancel->cancelled()) throw Cancelled();
    // 2. The union of both sides' samples on every control edge, canonical from the lower vertex.
    std::map<std::uint64_t, std::map<std::int64_t, int>> edgeSamples;  // edge -> fraction -> depth
    for (int k = 0; k < K; ++k) {
        const Tri& f = ctrl.faces[k];
        for (const auto& [key, d] : per[k].depth) {
            std::int64_t frac = 0;
            const int j = edgeOf(key, frac);
            if (j < 0) continue;
            const int a = f[j], b = f[(j + 1) % 3];
            const std::int64_t canon = a < b ? frac : kScale - frac;
            auto [it, ins] = edgeSamples[edgeKey(a, b)].emplace(canon, d);
            if (!ins) it->second = std::min(it->second, d);
        }
    }

    // 3. Global vertex ids: control vertices, then edge samples, then interiors.
    EpsSampling out;
    out.eps = o.eps;
    out.criterion = o.criterion;
    const int V = int(ctrl.points.size());
    out.samples.resize(V);
    std::vector<char> assigned(V, 0);
    std::map<std::pair<std::uint64_t, std::int64_t>, int> edgeId;
    for (auto& [e, fracs] : edgeSamples)
        for (auto& [frac, d] : fracs) {
            edgeId[{e, frac}] = int(out.samples.size());
            EpsSample smp;
            smp.patch = -1;
            smp.depth = d;
            out.samples.push_back(smp);
        }
    std::vector<std::vector<Vec2>> patchUV(K);
    std::vector<std::vector<int>> patchIds(K);
    std::vector<std::array<std::vector<int>, 3>> patchBoundary(K);
    for (int k = 0; k < K; ++k) {
        if (cancel && (k & 15) == 0 && cancel->cancelled()) throw Cancelled();
        const Tri& f = ctrl.faces[k];
        auto& uv = patchUV[k];
        auto& ids = patchIds[k];
        auto& bnd = patchBoundary[k];
        auto claim = [&](int id, const Key& key, int d) {
            EpsSample& smp = out.samples[id];
            if (smp.patch < 0 || (id < V && !assigned[id])) {
                smp.patch = k;
                const Vec2 x = toUV(key);
                smp.u = x.x();
                smp.v = x.y();
                smp.depth = d;
                if (id < V) assigned[id] = 1;
            }
        };
        const Key corners[3] = {{0, 0}, {kScale, 0}, {0, kScale}};
        for (int j = 0; j < 3; ++j) {
            const int id = f[j];
            uv.push_back(toUV(corners[j]));
            ids.push_back(id);
            if (!assigned[id]) out.samples[id].patch = -1;
            claim(id, corners[j], 0);
        }
        for (int j = 0; j < 3; ++j) {
            const int a = f[j], b = f[(j + 1) % 3];
            const std::uint64_t e = edgeKey(a, b);
            std::vector<std::pair<std::int64_t, int>> along;  // fraction from corner j -> local index
            along.emplace_back(0, j);
            along.emplace_back(kScale, (j + 1) % 3);
            for (const auto& [canon, d] : edgeSamples[e]) {
                const std::int64_t frac = a < b ? canon : kScale - canon;
                const int id = edgeId.at({e, canon});
                claim(id, keyOnEdge(j, frac), d);
                along.emplace_back(frac, int(uv.size()));
                uv.push_back(toUV(keyOnEdge(j, frac)));
                ids.push_back(id);
            }
            std::sort(along.begin(), along.end());
            for (const auto& [frac, local] : along) bnd[j].push_back(local);
        }
        for (const auto& [key, d] : per[k].depth) {
            std::int64_t frac;
            if (edgeOf(key, frac) >= 0 || key == corners[0] || key == corners[1] || key == corners[2]) continue;
            EpsSample smp;
            smp.patch = k;
            const Vec2 x = toUV(key);
            smp.u = x.x();
            smp.v = x.y();
            smp.depth = d;
            uv.push_back(x);
            ids.push_back(int(out.samples.size()));
            out.samples.push_back(smp);
        }
    }

    // 4. Positions and lfs once per global vertex, then the per-patch CDTs.
    std::vector<std::vector<Tri>> patchTris(K);
    {
        StageProgress stage("triangulation", K, progress, cancel);
        // Millions of lfs queries at small eps: checked per block, not only per patch below.
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, out.samples.size(), 1024),
                          [&](const tbb::blocked_range<std::size_t>& range) {
                              stage.checkCancelled();
                              for (std::size_t i = range.begin(); i != range.end(); ++i) {
                                  EpsSample& smp = out.samples[i];
                                  smp.p = s.position(smp.patch, smp.u, smp.v);
                                  smp.lfs = lfs.lfs(smp.p);
                              }
                          });
        tbb::parallel_for(0, K, [&](int k) {
            for (const Tri& t : triangulatePatchSamples(patchUV[k], patchBoundary[k]))
                patchTris[k].push_back({patchIds[k][t[0]], patchIds[k][t[1]], patchIds[k][t[2]]});
            stage.step();
        });
        stage.finish();
    }
    for (int k = 0; k < K; ++k) {
        out.triangles.insert(out.triangles.end(), patchTris[k].begin(), patchTris[k].end());
        out.subTriangles += per[k].subTriangles;
        out.discarded += per[k].discarded;
        out.depthCapped += per[k].depthCapped;
        out.unproven += per[k].unproven;
        out.maxDepth = std::max(out.maxDepth, per[k].maxDepth);
    }
    out.singularRadius = delta;
    for (const ExtraordinaryVertex& ev : extraordinaryVertices(ctrl)) out.singularVertices += ev.singular();
    return out;
}

}  // namespace medialoop
