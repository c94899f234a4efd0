#include "medialoop/medial/LfsRefinement.h"
#include "medialoop/base/Errors.h"
#include "medialoop/medial/LfsOracle.h"
#include "medialoop/mesh/ExtraordinaryVertices.h"
#include "medialoop/surface/PatchBvh.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <memory>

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

// A foot triangle in its patch's (u, v), the unit the refinement splits: global vertex ids
// (one sphere per side and id) and their coordinates in the triangle's patch.
struct DomainTriangle {
    int patch;
    Tri ids;
    std::array<Vec2, 3> uv;
};

// The foot points added by one round: the midpoints of the flagged triangles' edges, one per
// edge (a patch-boundary edge's midpoint is the same surface point from either side).
struct RoundPoints {
    std::vector<SurfaceSample> samples;
    std::vector<int> neighbour;  // an endpoint of the split edge: the sphere search starts from it
};

// lfs from a soup that only grows: the union of the soups added round by round, one tree each,
// so that a round builds a tree over its own triangles only (the distance to a union is the
// smallest distance to its parts). Per point, the distance over the layers already asked is
// kept, so that each round queries the newest layer only (the same minimum, in fewer queries).
class GrowingSoupLfs {
public:
    explicit GrowingSoupLfs(const MedialAxis& axis) { layers_.push_back(std::make_unique<LfsOracle>(axis)); }
    void add(const MedialAxis& axis, std::size_t innerFrom, std::size_t outerFrom) {
        MedialAxis part;
        part.inner.points = axis.inner.points, part.outer.points = axis.outer.points;
        part.inner.triangles.assign(axis.inner.triangles.begin() + long(innerFrom), axis.inner.triangles.end());
        part.outer.triangles.assign(axis.outer.triangles.begin() + long(outerFrom), axis.outer.triangles.end());
        layers_.push_back(std::make_unique<LfsOracle>(part));
    }
    void resize(std::size_t points) {
        upTo_.resize(points, std::numeric_limits<double>::infinity());
        asked_.resize(points, 0);
    }
    // Over the first N layers (the soup as it was after round N - 1) at point ID, at Q. Calls
    // for different ids may run concurrently; N never decreases for one id.
    double lfs(std::size_t id, const Vec3& q, std::size_t n) {
        for (; asked_[id] < n; ++asked_[id]) upTo_[id] = std::min(upTo_[id], layers_[asked_[id]]->lfs(q));
        return upTo_[id];
    }
    std::size_t layers() const { return layers_.size(); }
private:
    std::vector<std::unique_ptr<LfsOracle>> layers_;
    std::vector<double> upTo_;
    std::vector<std::size_t> asked_;
};

bool boundedTriangle(const std::vector<MedialSphere>& s, const Tri& t) {
    return s[std::size_t(t[0])].status != SphereStatus::Unbounded && s[std::size_t(t[1])].status != SphereStatus::Unbounded &&
           s[std::size_t(t[2])].status != SphereStatus::Unbounded;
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
    std::vector<char> estimatedAt(foot.vertices.size(), 0);  // between the coarser points, off the EV corners
    for (int k = 0; k < K; ++k) {
        std::map<std::pair<long, long>, int> fineIndex;
        const auto& uv = foot.patchUV[std::size_t(k)];
        const auto& ids = foot.patchVertexIds[std::size_t(k)];
        for (std::size_t i = 0; i < uv.size(); ++i) {
            const auto [a, b] = gridIndex(uv[i], level);
            fineIndex[{a, b}] = ids[i];
            if (!(a % ratio == 0 && b % ratio == 0) && !nearSingularCorner(surface.patch(k), uv[i], level))
                estimatedAt[std::size_t(ids[i])] = 1;
        }
        std::vector<int> global(coarseUV.size());
        for (std::size_t i = 0; i < coarseUV.size(); ++i) global[i] = fineIndex.at(gridIndex(coarseUV[i], level));
        for (const Tri& t : coarseLocal) {
            const Tri g{global[std::size_t(t[0])], global[std::size_t(t[1])], global[std::size_t(t[2])]};
            if (boundedTriangle(spheres.inner, g)) coarse.inner.triangles.push_back(g);
            if (boundedTriangle(spheres.outer, g)) coarse.outer.triangles.push_back(g);
        }
    }
    // Per foot point (and later per added point): its latest estimate, -1 where none is taken.
    std::vector<double> eta(foot.vertices.size(), -1.0);
    std::vector<int> pointPatch(foot.vertices.size());
    std::vector<Vec3> position(foot.vertices.size());
    for (std::size_t i = 0; i < foot.vertices.size(); ++i)
        pointPatch[i] = foot.vertices[i].patch, position[i] = foot.vertices[i].geom.p;
    GrowingSoupLfs soups(axis);  // its first layer: the level-l soups
    soups.resize(position.size());
    {
        const LfsOracle half(coarse);
        tbb::parallel_for(std::size_t(0), foot.vertices.size(), [&](std::size_t i) {
            if (estimatedAt[i]) eta[i] = relativeEstimate(half.lfs(position[i]), soups.lfs(i, position[i], 1), ratio);
        });
        for (char c : estimatedAt) out.pointsEstimated += c;
    }
    for (std::size_t i = 0; i < eta.size(); ++i)
        out.patchEta[std::size_t(pointPatch[i])] = std::max(out.patchEta[std::size_t(pointPatch[i])], eta[i]);
    out.etaBefore = *std::max_element(out.patchEta.begin(), out.patchEta.end());

    // The foot triangles in their patches' (u, v).
    std::vector<DomainTriangle> current;
    {
        std::vector<std::map<int, Vec2>> uvOf{std::size_t(K)};
        for (int k = 0; k < K; ++k)
            for (std::size_t i = 0; i < foot.patchUV[std::size_t(k)].size(); ++i)
                uvOf[std::size_t(k)][foot.patchVertexIds[std::size_t(k)][i]] = foot.patchUV[std::size_t(k)][i];
        for (std::size_t t = 0; t < foot.triangles.size(); ++t) {
            const int k = foot.trianglePatch[t];
            const Tri& ids = foot.triangles[t];
            current.push_back({k, ids, {uvOf[std::size_t(k)].at(ids[0]), uvOf[std::size_t(k)].at(ids[1]), uvOf[std::size_t(k)].at(ids[2])}});
        }
    }
    std::vector<MedialSphere> inner = spheres.inner, outer = spheres.outer;

    // Rounds: every triangle with a point above the target is split 1-to-4 at its edge
    // midpoints (all triangles at such a point: its whole neighbourhood), the children's
    // spheres and soup triangles added, and the estimate taken again at the children's points
    // from the soups before and after (ratio 2). Cost follows the points above the target.
    for (int round = 1; round <= options.maxRounds; ++round) {
        std::vector<const DomainTriangle*> flagged;
        for (const DomainTriangle& t : current)
            if (eta[std::size_t(t.ids[0])] > options.target || eta[std::size_t(t.ids[1])] > options.target ||
                eta[std::size_t(t.ids[2])] > options.target)
                flagged.push_back(&t);
        if (flagged.empty()) break;
        out.rounds = round;
        // New points in the order the flagged triangles name their edges: deterministic.
        RoundPoints added;
        std::map<std::pair<int, int>, int> midpointOf;
        std::vector<DomainTriangle> children;
        const int first = int(inner.size());
        for (const DomainTriangle* t : flagged) {
            int mid[3];
            for (int e = 0; e < 3; ++e) {
                const int a = t->ids[std::size_t(e)], b = t->ids[std::size_t((e + 1) % 3)];
                const auto key = std::minmax(a, b);
                auto [it, isNew] = midpointOf.emplace(std::pair{key.first, key.second}, first + int(added.samples.size()));
                if (isNew) {
                    const Vec2 m = 0.5 * (t->uv[std::size_t(e)] + t->uv[std::size_t((e + 1) % 3)]);
                    added.samples.push_back({t->patch, m.x(), m.y(), surface.evaluate(t->patch, m.x(), m.y())});
                    added.neighbour.push_back(key.first);
                }
                mid[e] = it->second;
            }
            const Vec2 m0 = 0.5 * (t->uv[0] + t->uv[1]), m1 = 0.5 * (t->uv[1] + t->uv[2]), m2 = 0.5 * (t->uv[2] + t->uv[0]);
            children.push_back({t->patch, {t->ids[0], mid[0], mid[2]}, {t->uv[0], m0, m2}});
            children.push_back({t->patch, {mid[0], t->ids[1], mid[1]}, {m0, t->uv[1], m1}});
            children.push_back({t->patch, {mid[2], mid[1], t->ids[2]}, {m2, m1, t->uv[2]}});
            children.push_back({t->patch, {mid[0], mid[1], mid[2]}, {m0, m1, m2}});
        }
        const std::size_t n = added.samples.size();
        inner.resize(inner.size() + n), outer.resize(outer.size() + n);
        StageProgress stage("lfs refinement (round " + std::to_string(round) + ")", long(n), progress, cancel);
        tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
            stage.checkCancelled();
            const SurfaceSample& s = added.samples[i];
            const std::size_t id = std::size_t(first) + i, from = std::size_t(added.neighbour[i]);
            inner[id] = growMedialSphere(surface, bvh, s, -1, options.spheres, &inner[from]);
            outer[id] = growMedialSphere(surface, bvh, s, +1, options.spheres, &outer[from]);
            stage.step();
        });
        stage.finish();
        out.addedFootPoints += long(n);
        const std::size_t innerFrom = axis.inner.triangles.size(), outerFrom = axis.outer.triangles.size();
        for (std::size_t i = 0; i < n; ++i) {
            const std::size_t id = std::size_t(first) + i;
            axis.inner.points.push_back(inner[id].centre), axis.inner.radii.push_back(inner[id].radius);
            axis.outer.points.push_back(outer[id].centre), axis.outer.radii.push_back(outer[id].radius);
            position.push_back(added.samples[i].geom.p);
            pointPatch.push_back(added.samples[i].patch);
            const SurfaceSample& s = added.samples[i];
            estimatedAt.push_back(!nearSingularCorner(surface.patch(s.patch), {s.u, s.v}, level));
        }
        for (const DomainTriangle& t : children) {
            if (boundedTriangle(inner, t.ids)) axis.inner.triangles.push_back(t.ids);
            if (boundedTriangle(outer, t.ids)) axis.outer.triangles.push_back(t.ids);
        }
        soups.add(axis, innerFrom, outerFrom);
        soups.resize(position.size());
        const std::size_t before = soups.layers() - 1, after = soups.layers();
        // The children's points, old and new, estimated from the soups before and after.
        eta.resize(position.size(), -1.0);
        std::vector<int> touched;
        for (const DomainTriangle& t : children)
            for (int id : t.ids) touched.push_back(id);
        std::sort(touched.begin(), touched.end());
        touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
        tbb::parallel_for(std::size_t(0), touched.size(), [&](std::size_t j) {
            const std::size_t id = std::size_t(touched[j]);
            if (!estimatedAt[id]) return;
            const double coarser = soups.lfs(id, position[id], before);
            eta[id] = relativeEstimate(coarser, soups.lfs(id, position[id], after), 2);
        });
        for (int id : touched) out.pointsEstimated += estimatedAt[std::size_t(id)];
        for (const DomainTriangle* t : flagged)
            out.patchLevel[std::size_t(t->patch)] = std::max(out.patchLevel[std::size_t(t->patch)], level << round);
        current = std::move(children);
    }
    std::fill(out.patchEta.begin(), out.patchEta.end(), 0.0);
    for (std::size_t i = 0; i < eta.size(); ++i)
        out.patchEta[std::size_t(pointPatch[i])] = std::max(out.patchEta[std::size_t(pointPatch[i])], eta[i]);
    out.eta = *std::max_element(out.patchEta.begin(), out.patchEta.end());
    return out;
}

}  // namespace medialoop
