#include "medialoop/sampling/TessellationRates.h"
#include "medialoop/base/Errors.h"
#include "medialoop/base/Geometry.h"
#include "medialoop/base/Parameters.h"
#include "medialoop/mesh/ExtraordinaryVertices.h"
#include "medialoop/sampling/EnclosingSphere.h"
#include "medialoop/sampling/EpsSampling.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

namespace medialoop {
namespace {

// Edge rates: the larger rate of the edge's two patches.
void shareEdgeRates(const TriMesh& ctrl, TessellationRates& out) {
    out.rates.edge.clear();
    for (std::size_t k = 0; k < ctrl.faces.size(); ++k)
        for (int j = 0; j < 3; ++j) {
            const Tri& f = ctrl.faces[k];
            int& r = out.rates.edge[edgeKey(f[j], f[(j + 1) % 3])];
            r = std::max(r, out.rates.inner[k]);
        }
    for (std::size_t k = 0; k < ctrl.faces.size(); ++k)
        for (int j = 0; j < 3; ++j) out.patches[k].edges[j] = out.rates.edgeRate(ctrl, int(k), j);
}

struct PatchCheck {
    long certified = 0, unproven = 0, failing = 0;
    double worst = 0;  // largest 3 r / (eps lfs(c)) over the failing facets
};

// The criterion on every facet of patch K's Bfr tessellation at its current rates.
PatchCheck checkPatch(const LimitSurface& s, const LfsOracle& lfs, const TessellationRates& tr, int k,
                      const TessellationRateOptions& o, double tau, double delta) {
    const PatchRateInfo& p = tr.patches[k];
    std::vector<Vec2> uv;
    std::vector<Tri> facets;
    tessellateDomainWithRates({p.edges[0], p.edges[1], p.edges[2], p.rate}, uv, facets);
    const std::vector<Vec3> singular = singularCornerPoints(s, k);
    CertifiedMaxOptions cover = o.cover;
    cover.pad = std::max(cover.pad, 1e-9 * s.diameter());  // as EpsSampling: corners evaluated twice
    PatchCheck c;
    for (const Tri& f : facets) {
        if (o.criterion == EpsCriterion::Tight && epsCovered(s, lfs, k, uv[f[0]], uv[f[1]], uv[f[2]], o.eps, cover)) {
            ++c.certified;
            continue;
        }
        const EnclosingSphere ball = enclosingSphere(s, k, uv[f[0]], uv[f[1]], uv[f[2]], o.centreLevel, tau);
        const double need = 3 * ball.radius / o.eps, have = lfs.lfs(ball.centre);
        if (have > need) {
            ++c.certified;
            continue;
        }
        bool nearSingular = false;
        for (const Vec3& q : singular) nearSingular |= (ball.centre - q).norm() + ball.radius <= delta;
        if (nearSingular) {
            ++c.unproven;
            continue;
        }
        ++c.failing;
        c.worst = std::max(c.worst, have > 0 ? need / have : std::numeric_limits<double>::infinity());
    }
    return c;
}

}  // namespace

const char* toString(RateSource s) { return s == RateSource::MinLfs ? "min" : "mean"; }

TessellationRates computeTessellationRates(const LimitSurface& s, const LfsOracle& lfs,
                                           const TessellationRateOptions& o, const ProgressCallback& progress,
                                           const CancelToken* cancel) {
    checkEps(o.eps);
    if (o.maxRate < 1 || o.maxRate > kMaxTessellationRate)
        throw InputError("maximal rate " + std::to_string(o.maxRate) + " outside [1, " +
                         std::to_string(kMaxTessellationRate) + "]");
    const int K = s.numPatches();
    const double tau = tauMesh(s.diameter(), o.tolExp);
    EpsSamplingOptions so;
    so.tolExp = o.tolExp;
    so.singularRadius = o.singularRadius;
    const double delta = singularRadius(so, s.diameter());

    TessellationRates out;
    out.eps = o.eps;
    out.from = o.from;
    out.singularRadius = delta;
    out.patches.assign(K, {});
    out.rates.inner.assign(K, 1);

    // The first guess: a patch of enclosing radius R0 split at rate n has facets of radius
    // about R0 / n, so n = 3 R0 / (eps lfs) meets Eq. (3.13) with the patch's min or mean lfs.
    std::vector<Vec2> probeUV;
    std::vector<Tri> probeTris;
    tessellateDomain(o.probeLevel, probeUV, probeTris);
    {
        StageProgress stage("rates: lfs per patch", K, progress, cancel);
        tbb::parallel_for(0, K, [&](int k) {
            PatchRateInfo& p = out.patches[k];
            const std::vector<Vec3> singular = singularCornerPoints(s, k);
            double mn = std::numeric_limits<double>::infinity(), sum = 0;
            int n = 0;
            for (const Vec2& q : probeUV) {
                const Vec3 x = s.position(k, q.x(), q.y());
                bool nearSingular = false;
                for (const Vec3& e : singular) nearSingular |= (x - e).norm() <= delta;
                if (nearSingular) continue;  // lfs -> 0 there: left to delta
                const double l = lfs.lfs(x);
                mn = std::min(mn, l);
                sum += l;
                ++n;
            }
            p.lfsMin = n ? mn : 0;
            p.lfsMean = n ? sum / n : 0;
            p.patchRadius = enclosingSphere(s, k, Vec2(0, 0), Vec2(1, 0), Vec2(0, 1), o.centreLevel, tau).radius;
            const double l = o.from == RateSource::MinLfs ? p.lfsMin : p.lfsMean;
            // The tight criterion accepts facets about 3 times wider (docs/EPS_CRITERION.md).
            const double need = (o.criterion == EpsCriterion::Tight ? 1 : 3) * p.patchRadius / o.eps;
            const double guess = l > 0 ? std::ceil(need / l) : double(o.maxRate);
            p.rate = int(std::clamp(guess, 1.0, double(o.maxRate)));
            out.rates.inner[k] = p.rate;
            stage.step();
        });
        stage.finish();
    }
    shareEdgeRates(s.controlMesh(), out);
    if (o.from == RateSource::MeanLfs) return out;

    // Certification: check every facet of every patch whose rates changed; raise the rate of
    // a failing patch by its worst shortfall (facet radius ~ 1 / rate), until all pass.
    std::vector<char> dirty(K, 1);
    std::vector<PatchCheck> checks(K);
    for (;;) {
        ++out.rounds;
        StageProgress stage("rates: certifying facets (round " + std::to_string(out.rounds) + ")", K, progress, cancel);
        tbb::parallel_for(0, K, [&](int k) {
            if (dirty[k]) checks[k] = checkPatch(s, lfs, out, k, o, tau, delta);
            stage.step();
        });
        stage.finish();
        bool raised = false;
        const std::vector<int> oldInner = out.rates.inner;
        for (int k = 0; k < K; ++k) {
            if (checks[k].failing == 0 || out.rates.inner[k] >= o.maxRate) continue;
            const int r = out.rates.inner[k];
            // The seed's shortfall; the tight criterion's is about a third of it, and every
            // round raises the rate by at least a quarter.
            const double worst = checks[k].worst / (o.criterion == EpsCriterion::Tight ? 3 : 1);
            const double factor = std::isfinite(worst) ? std::max(1.25, 1.1 * worst) : 2.0;
            out.rates.inner[k] = std::min(o.maxRate, std::max(r + 1, int(std::ceil(r * factor))));
            out.patches[k].rate = out.rates.inner[k];
            raised = true;
        }
        if (!raised) break;
        const std::vector<std::array<int, 3>> before = [&] {
            std::vector<std::array<int, 3>> e(K);
            for (int k = 0; k < K; ++k) e[k] = out.patches[k].edges;
            return e;
        }();
        shareEdgeRates(s.controlMesh(), out);
        for (int k = 0; k < K; ++k) dirty[k] = out.patches[k].edges != before[k] || out.rates.inner[k] != oldInner[k];
    }
    for (int k = 0; k < K; ++k) {
        out.facetsCertified += checks[k].certified;
        out.facetsUnprovenWithinDelta += checks[k].unproven;
        out.facetsFailingAtRateCap += checks[k].failing;
    }
    return out;
}

}  // namespace medialoop
