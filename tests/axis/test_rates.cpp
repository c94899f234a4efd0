// Per-patch tessellation rates (seed ch. 6.1) checked by their consequences: any rates give a
// closed, consistently oriented, welded mesh on the limit surface; uniform rates reproduce the
// uniform tessellation; the certified (min-lfs) rates' vertices are an eps-sample by an
// independent finer check, on two bundled meshes and a torus; rates follow lfs.
#include "AxisTestUtil.h"
#include "medialoop/base/Errors.h"
#include "medialoop/base/Geometry.h"
#include "medialoop/mesh/ShapeGenerators.h"
#include "medialoop/sampling/EpsAnalysis.h"
#include "medialoop/sampling/TessellationRates.h"
#include "medialoop/surface/RateTessellation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <random>
#include <set>
#include <tuple>

using namespace axistest;

namespace {

constexpr int kFootLevel = 3;

const AxisRun& axisOf(const std::string& name) { return sharedAxis(name, kFootLevel); }

// Every directed edge once and its reverse once: closed, manifold along edges, oriented.
long badEdges(const Tessellation& t) {
    std::map<std::pair<int, int>, int> directed;
    for (const Tri& f : t.triangles)
        for (int i = 0; i < 3; ++i) ++directed[{f[i], f[(i + 1) % 3]}];
    long bad = 0;
    for (const auto& [e, n] : directed) {
        auto rev = directed.find({e.second, e.first});
        bad += n != 1 || rev == directed.end() || rev->second != 1;
    }
    return bad;
}

// Vertices in the same cell of size TOL (an unwelded seam would duplicate them).
long nearDuplicates(const std::vector<SurfaceSample>& v, double tol) {
    std::set<std::tuple<long long, long long, long long>> cells;
    long dup = 0;
    for (const auto& s : v) {
        const Vec3& p = s.geom.p;
        dup += !cells.insert({std::llround(p.x() / tol), std::llround(p.y() / tol), std::llround(p.z() / tol)}).second;
    }
    return dup;
}

PatchTessellationRates randomRates(const TriMesh& ctrl, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> rate(1, 9);
    PatchTessellationRates r;
    for (std::size_t k = 0; k < ctrl.faces.size(); ++k) r.inner.push_back(rate(rng));
    for (const Tri& f : ctrl.faces)
        for (int j = 0; j < 3; ++j) r.edge.emplace(edgeKey(f[j], f[(j + 1) % 3]), rate(rng));
    return r;
}

}  // namespace

// Arbitrary inner and edge rates (edge rates unrelated to the patches'): the welded mesh is
// closed and oriented, has Euler characteristic 2 - 2g of the control mesh, the vertex count
// V + sum(edge rate - 1) + interior points, every vertex on the limit surface, no seam
// duplicates.
TEST(RateTessellation, AnyRatesGiveAClosedWeldedMesh) {
    const TriMesh ctrl = loadControlMesh(asset("eight400.off")).mesh;
    const LimitSurface s(ctrl);
    const PatchTessellationRates r = randomRates(ctrl, 7);
    const Tessellation t = tessellateWithRates(s, r);
    EXPECT_EQ(badEdges(t), 0);
    std::set<std::pair<int, int>> edges;
    for (const Tri& f : t.triangles)
        for (int i = 0; i < 3; ++i) edges.insert(std::minmax(f[i], f[(i + 1) % 3]));
    const long chi = long(t.vertices.size()) - long(edges.size()) + long(t.triangles.size());
    EXPECT_EQ(chi, -2);  // eight400: genus 2
    long expected = long(ctrl.points.size());
    for (const auto& [key, rate] : r.edge) expected += rate - 1;
    for (std::size_t k = 0; k < ctrl.faces.size(); ++k) {
        std::vector<Vec2> uv;
        std::vector<Tri> tris;
        tessellateDomainWithRates({r.edgeRate(ctrl, int(k), 0), r.edgeRate(ctrl, int(k), 1), r.edgeRate(ctrl, int(k), 2),
                                   r.inner[k]},
                                  uv, tris);
        for (const Vec2& q : uv) expected += q.x() > 1e-12 && q.y() > 1e-12 && 1 - q.x() - q.y() > 1e-12;
    }
    EXPECT_EQ(long(t.vertices.size()), expected);
    for (std::size_t i = 0; i < t.vertices.size(); i += 17) {
        const SurfaceSample& v = t.vertices[i];
        EXPECT_LT((s.position(v.patch, v.u, v.v) - v.geom.p).norm(), 1e-12 * s.diameter());
    }
    EXPECT_EQ(nearDuplicates(t.vertices, 1e-9 * s.diameter()), 0);
}

// Every rate L: the same points and as many triangles as the uniform tessellation at L.
TEST(RateTessellation, UniformRatesAreTheUniformTessellation) {
    const TriMesh ctrl = makeTorus(3, 1, 12, 6);
    const LimitSurface s(ctrl);
    for (int L : {1, 2, 5}) {
        PatchTessellationRates r;
        r.inner.assign(ctrl.faces.size(), L);
        for (const Tri& f : ctrl.faces)
            for (int j = 0; j < 3; ++j) r.edge[edgeKey(f[j], f[(j + 1) % 3])] = L;
        const Tessellation a = tessellateWithRates(s, r), b = tessellate(s, L);
        ASSERT_EQ(a.vertices.size(), b.vertices.size()) << L;
        EXPECT_EQ(a.triangles.size(), b.triangles.size()) << L;
        std::vector<Vec3> pb;
        for (const auto& v : b.vertices) pb.push_back(v.geom.p);
        PointIndex index(pb);
        double worst = 0;
        for (const auto& v : a.vertices) worst = std::max(worst, index.nearestDistance(v.geom.p));
        EXPECT_LT(worst, 1e-12 * s.diameter()) << L;
    }
}

TEST(RateTessellation, RejectsMissingAndOutOfRangeRates) {
    const TriMesh ctrl = makeTorus(3, 1, 12, 6);
    const LimitSurface s(ctrl);
    PatchTessellationRates r;
    r.inner.assign(ctrl.faces.size(), 2);
    EXPECT_THROW(tessellateWithRates(s, r), InputError);  // no edge rates
    for (const Tri& f : ctrl.faces)
        for (int j = 0; j < 3; ++j) r.edge[edgeKey(f[j], f[(j + 1) % 3])] = 2;
    r.inner[3] = 0;
    EXPECT_THROW(tessellateWithRates(s, r), InputError);
}

class CertifiedRates : public ::testing::TestWithParam<std::pair<std::string, double>> {};

// delta for the bundled meshes (their many valence-7 EVs would otherwise drive their patches'
// rates, and the test's time, up): 0.02 D; the analysis excludes the same disks.
TessellationRateOptions optionsFor(const AxisRun& run, const std::string& shape, double eps) {
    TessellationRateOptions o;
    o.eps = eps;
    if (shape != "torus") o.singularRadius = 0.02 * run.surface->diameter();
    return o;
}

// The min-lfs rates: every facet of the final tessellation passes Eq. (3.13) (or lies within
// delta of a singular EV), the two patches of each control edge agree on its rate, the mesh
// is closed, and an independent check on a tessellation not aligned with the facets (level
// 2 max rate + 1, at most 64) finds no point farther than eps lfs from the mesh's vertices.
TEST_P(CertifiedRates, VerticesAreAnEpsSample) {
    const auto& [shape, eps] = GetParam();
    const AxisRun& run = axisOf(shape);
    const TriMesh& ctrl = run.surface->controlMesh();
    TessellationRateOptions o = optionsFor(run, shape, eps);
    const TessellationRates tr = computeTessellationRates(*run.surface, *run.lfs, o);
    EXPECT_EQ(tr.facetsFailingAtRateCap, 0);
    const Tessellation t = tessellateWithRates(*run.surface, tr.rates);
    EXPECT_EQ(badEdges(t), 0);
    EXPECT_EQ(tr.facetsCertified + tr.facetsUnprovenWithinDelta, long(t.triangles.size()));
    int maxRate = 1;
    for (std::size_t k = 0; k < ctrl.faces.size(); ++k) {
        maxRate = std::max(maxRate, tr.patches[k].rate);
        for (int j = 0; j < 3; ++j) {
            // The shared rate is the larger of the two patches' rates: at least this one's.
            EXPECT_GE(tr.patches[k].edges[j], tr.patches[k].rate);
            EXPECT_EQ(tr.patches[k].edges[j], tr.rates.edgeRate(ctrl, int(k), j));
        }
    }
    EpsSampling q;
    q.eps = eps;
    q.singularRadius = tr.singularRadius;
    for (const auto& v : t.vertices) q.samples.push_back({v.patch, v.u, v.v, v.geom.p, 0, 0.0});
    const int level = std::clamp(2 * maxRate + 1, 24, 64);
    const EpsAnalysis an = analyzeEpsSampling(*run.surface, q, *run.lfs, level);
    std::printf("%s eps %.2f: rates up to %d, %zu triangles, %d rounds; check at level %d (%zu points): max ratio "
                "%.3f, %ld violations\n",
                shape.c_str(), eps, maxRate, t.triangles.size(), tr.rounds, level, an.points.size(), an.maxRatio,
                an.violations);
    EXPECT_EQ(an.violations, 0);
    EXPECT_LT(an.maxRatio, eps);

    // The renderer's mean-lfs rule never asks for more, and certification never lowers a guess.
    o.from = RateSource::MeanLfs;
    const TessellationRates mean = computeTessellationRates(*run.surface, *run.lfs, o);
    for (std::size_t k = 0; k < ctrl.faces.size(); ++k) EXPECT_LE(mean.patches[k].rate, tr.patches[k].rate);
}

INSTANTIATE_TEST_SUITE_P(Shapes, CertifiedRates,
                         ::testing::Values(std::make_pair(std::string("eight400"), 1.0),
                                           std::make_pair(std::string("bunny440"), 1.0),
                                           std::make_pair(std::string("torus"), 1.0),
                                           std::make_pair(std::string("torus"), 0.5)));

// The rates follow lfs: on eight400 the third of the patches with the smallest lfs / size
// carries a clearly higher total rate than the third with the largest.
TEST(CertifiedRatesGrading, SmallFeaturesGetHigherRates) {
    const AxisRun& run = axisOf("eight400");
    const TessellationRates tr = computeTessellationRates(*run.surface, *run.lfs, optionsFor(run, "eight400", 1.0));
    std::vector<std::pair<double, int>> byScale;  // (lfs / patch radius, rate)
    for (const auto& p : tr.patches) byScale.push_back({p.lfsMin / p.patchRadius, p.rate});
    std::sort(byScale.begin(), byScale.end());
    const std::size_t third = byScale.size() / 3;
    double low = 0, high = 0;
    for (std::size_t i = 0; i < third; ++i) low += byScale[i].second, high += byScale[byScale.size() - 1 - i].second;
    EXPECT_GT(low, 1.5 * high);
}

// The tight criterion accepts every facet the seed's accepts, so starting lower it reaches a
// certified tessellation with fewer triangles; both pass the independent check.
TEST(CertifiedRatesCriterion, TightNeedsFewerTrianglesThanTheSeeds) {
    const AxisRun& run = axisOf("torus");
    long triangles[2] = {0, 0};
    for (EpsCriterion c : {EpsCriterion::Tight, EpsCriterion::Seed}) {
        TessellationRateOptions o = optionsFor(run, "torus", 0.5);
        o.criterion = c;
        const TessellationRates tr = computeTessellationRates(*run.surface, *run.lfs, o);
        EXPECT_EQ(tr.facetsFailingAtRateCap, 0);
        const Tessellation t = tessellateWithRates(*run.surface, tr.rates);
        triangles[c == EpsCriterion::Seed] = long(t.triangles.size());
        EpsSampling q;
        q.eps = o.eps;
        for (const auto& v : t.vertices) q.samples.push_back({v.patch, v.u, v.v, v.geom.p, 0, 0.0});
        const EpsAnalysis an = analyzeEpsSampling(*run.surface, q, *run.lfs, 33);
        std::printf("torus eps 0.5, %s: %zu triangles, max ratio %.3f\n", toString(c), t.triangles.size(), an.maxRatio);
        EXPECT_EQ(an.violations, 0) << toString(c);
    }
    EXPECT_LT(2 * triangles[0], triangles[1]);
}

TEST(CertifiedRatesOptions, RejectsBadEpsAndRateCap) {
    const AxisRun& run = axisOf("torus");
    TessellationRateOptions o;
    o.eps = 0;
    EXPECT_THROW(computeTessellationRates(*run.surface, *run.lfs, o), InputError);
    o.eps = 0.5;
    o.maxRate = 0;
    EXPECT_THROW(computeTessellationRates(*run.surface, *run.lfs, o), InputError);
}
