#include "medialoop/medial/LfsRefinement.h"
#include "medialoop/base/Errors.h"
#include "medialoop/medial/LfsOracle.h"
#include "medialoop/mesh/ExtraordinaryVertices.h"
#include "medialoop/surface/PatchBvh.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace medialoop {
namespace {

// A domain's (u, v) in units of 1/LEVEL: integers, which say which coarser domains hold it.
std::pair<long, long> gridIndex(const Vec2& uv, int level) {
    return {std::lround(uv.x() * level), std::lround(uv.y() * level)};
}

// In the corner sub-patch of a singular EV, where lfs -> 0 and no relative estimate means much.
bool nearSingularCorner(const PatchInfo& info, const Vec2& uv, int level) {
    const double w[3] = {1 - uv.x() - uv.y(), uv.x(), uv.y()};
    for (int i = 0; i < 3; ++i)
        if (info.cornerExtraordinary[i] && !loopEigenstructure(info.cornerValence[i]).boundedCurvature &&
            w[i] > 1 - 2.0 / level)
            return true;
    return false;
}

// Richardson for a second-order error and spacings h and P h: err(h) ~ |lfs_Ph - lfs_h| / (P^2 - 1).
double relativeEstimate(double coarse, double fine, int ratio) {
    return fine > 0 ? std::abs(coarse - fine) / ((ratio * ratio - 1) * fine) : 0.0;
}

int smallestPrimeFactor(int n) {
    for (int p = 2; p * p <= n; ++p)
        if (n % p == 0) return p;
    return n;
}

// One patch's foot points, spheres and soup triangles at a finer level.
struct PatchRefinement {
    std::vector<SurfaceSample> samples;
    std::vector<MedialSphere> inner, outer;
};

void appendSoup(MedialSoup& soup, const std::vector<MedialSphere>& spheres, const std::vector<Tri>& local) {
    const int base = int(soup.points.size());
    for (const MedialSphere& m : spheres) soup.points.push_back(m.centre), soup.radii.push_back(m.radius);
    for (const Tri& t : local) {
        if (spheres[t[0]].status == SphereStatus::Unbounded || spheres[t[1]].status == SphereStatus::Unbounded ||
            spheres[t[2]].status == SphereStatus::Unbounded)
            continue;
        soup.triangles.push_back({base + t[0], base + t[1], base + t[2]});
    }
}

}  // namespace

LfsRefinement refineLfs(const LimitSurface& surface, const PatchBvh& bvh, const Tessellation& foot,
                        const MedialSpheres& spheres, MedialAxis& axis, const LfsRefinementOptions& options,
                        const ProgressCallback& progress, const CancelToken* cancel) {
    const int level = foot.level, K = surface.numPatches();
    if (level < 2) throw InputError("the lfs error estimate needs a foot-point level l >= 2, got " + std::to_string(level));
    // The coarser soup over the level-l/P vertices, P the smallest prime factor of l (2 for even
    // l; 3 -> 1, the control vertices, for l = 3): they are level-l vertices, so it costs no sphere.
    const int ratio = smallestPrimeFactor(level);
    LfsRefinement out;
    out.patchLevel.assign(std::size_t(K), level);
    out.patchEta.assign(std::size_t(K), 0.0);

    // Round 0: the soups over the level-l/P foot points.
    std::vector<Vec2> coarseUV;
    std::vector<Tri> coarseLocal;
    tessellateDomain(level / ratio, coarseUV, coarseLocal);
    MedialAxis coarse;
    coarse.inner.points = axis.inner.points;
    coarse.outer.points = axis.outer.points;
    for (int k = 0; k < K; ++k) {
        std::map<std::pair<long, long>, int> fineIndex;
        const auto& uv = foot.patchUV[std::size_t(k)];
        for (std::size_t i = 0; i < uv.size(); ++i) fineIndex[gridIndex(uv[i], level)] = foot.patchVertexIds[std::size_t(k)][i];
        std::vector<int> global(coarseUV.size());
        for (std::size_t i = 0; i < coarseUV.size(); ++i) global[i] = fineIndex.at(gridIndex(coarseUV[i], level));
        for (const Tri& t : coarseLocal) {
            const Tri g{global[std::size_t(t[0])], global[std::size_t(t[1])], global[std::size_t(t[2])]};
            for (auto [side, soup] : {std::pair{&spheres.inner, &coarse.inner}, {&spheres.outer, &coarse.outer}})
                if ((*side)[g[0]].status != SphereStatus::Unbounded && (*side)[g[1]].status != SphereStatus::Unbounded &&
                    (*side)[g[2]].status != SphereStatus::Unbounded)
                    soup->triangles.push_back(g);
        }
    }
    {
        const LfsOracle fine(axis), half(coarse);
        std::vector<long> counts(std::size_t(K), 0);
        tbb::parallel_for(0, K, [&](int k) {
            const auto& uv = foot.patchUV[std::size_t(k)];
            for (std::size_t i = 0; i < uv.size(); ++i) {
                const auto [a, b] = gridIndex(uv[i], level);
                if ((a % ratio == 0 && b % ratio == 0) || nearSingularCorner(surface.patch(k), uv[i], level)) continue;
                const Vec3& x = foot.vertices[std::size_t(foot.patchVertexIds[std::size_t(k)][i])].geom.p;
                out.patchEta[std::size_t(k)] =
                    std::max(out.patchEta[std::size_t(k)], relativeEstimate(half.lfs(x), fine.lfs(x), ratio));
                ++counts[std::size_t(k)];
            }
        });
        for (long c : counts) out.pointsEstimated += c;
    }
    out.etaBefore = *std::max_element(out.patchEta.begin(), out.patchEta.end());

    // Rounds: the patches above the target at the next level, estimated from their two finest.
    for (int round = 1; round <= options.maxRounds; ++round) {
        std::vector<int> flagged;
        for (int k = 0; k < K; ++k)
            if (out.patchEta[std::size_t(k)] > options.target) flagged.push_back(k);
        if (flagged.empty()) break;
        out.rounds = round;
        const int L = level << round;
        std::vector<Vec2> uv;
        std::vector<Tri> local;
        tessellateDomain(L, uv, local);
        std::vector<PatchRefinement> parts(flagged.size());
        StageProgress stage("lfs refinement (round " + std::to_string(round) + ")", long(flagged.size()), progress, cancel);
        tbb::parallel_for(std::size_t(0), flagged.size(), [&](std::size_t f) {
            stage.checkCancelled();
            const int k = flagged[f];
            PatchRefinement& part = parts[f];
            for (const Vec2& p : uv) part.samples.push_back({k, p.x(), p.y(), surface.evaluate(k, p.x(), p.y())});
            for (std::size_t i = 0; i < uv.size(); ++i) {
                // Each from its predecessor (Bfr's coordinate order walks the domain in rings).
                part.inner.push_back(growMedialSphere(surface, bvh, part.samples[i], -1, options.spheres, i ? &part.inner[i - 1] : nullptr));
                part.outer.push_back(growMedialSphere(surface, bvh, part.samples[i], +1, options.spheres, i ? &part.outer[i - 1] : nullptr));
            }
            stage.step();
        });
        stage.finish();
        const LfsOracle before(axis);
        for (const PatchRefinement& part : parts) {
            appendSoup(axis.inner, part.inner, local);
            appendSoup(axis.outer, part.outer, local);
            out.addedFootPoints += long(part.samples.size());
        }
        const LfsOracle after(axis);
        tbb::parallel_for(std::size_t(0), flagged.size(), [&](std::size_t f) {
            const int k = flagged[f];
            double eta = 0;
            for (std::size_t i = 0; i < uv.size(); ++i) {
                const auto [a, b] = gridIndex(uv[i], L);
                if ((a % 2 == 0 && b % 2 == 0) || nearSingularCorner(surface.patch(k), uv[i], level)) continue;
                const Vec3& x = parts[f].samples[i].geom.p;
                eta = std::max(eta, relativeEstimate(before.lfs(x), after.lfs(x), 2));
            }
            out.patchEta[std::size_t(k)] = eta;
            out.patchLevel[std::size_t(k)] = L;
        });
    }
    out.eta = *std::max_element(out.patchEta.begin(), out.patchEta.end());
    return out;
}

}  // namespace medialoop
