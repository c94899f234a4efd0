// eps-sampling (seed ch. 3.4-3.5) checked by its consequences: no point of a finer uniform
// tessellation farther than eps lfs from the samples, a closed, outward, watertight and
// self-intersection-free triangulation, nested samplings for decreasing eps, density
// following lfs, enclosing spheres that really enclose, and samples that are what they say.
#include "AxisTestUtil.h"
#include "TestUtil.h"
#include "medialoop/sampling/EnclosingSphere.h"
#include "medialoop/sampling/EpsAnalysis.h"
#include "medialoop/sampling/EpsSampling.h"
#include "medialoop/base/Errors.h"
#include "medialoop/mesh/ShapeGenerators.h"

#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <set>
#include <tuple>

using namespace axistest;

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

constexpr int kFootLevel = 3;  // l: foot-point level of the medial axis (kept coarse for speed)

TriMesh shapeMesh(const std::string& name) {
    if (name == "torus24x12") return makeTorus(3, 1, 24, 12);
    if (name == "cuboid") return makeCuboid(2, 1, 1);
    return loadControlMesh(asset(name + ".off")).mesh;
}

// One medial axis per shape and process: the parameterised cases share it.
const AxisRun& axisOf(const std::string& name) {
    static std::map<std::string, AxisRun> runs;
    auto it = runs.find(name);
    if (it == runs.end()) {
        const auto t0 = Clock::now();
        it = runs.emplace(name, runAxis(shapeMesh(name), kFootLevel)).first;
        std::printf("%s: medial axis at l = %d in %.2f s\n", name.c_str(), kFootLevel, secondsSince(t0));
    }
    return it->second;
}

EpsSampling sample(const AxisRun& run, double eps, EpsCriterion criterion = EpsSamplingOptions{}.criterion) {
    EpsSamplingOptions o;
    o.eps = eps;
    o.criterion = criterion;
    return computeEpsSampling(*run.surface, *run.lfs, o);
}

double signedVolume(const TriMesh& m) {
    double v = 0;
    for (const Tri& t : m.faces) v += m.points[t[0]].dot(m.points[t[1]].cross(m.points[t[2]]));
    return v / 6;
}

// Vertices at the same position, by exact sort and by a rounded hash (cells of TOL).
long duplicatePositions(const std::vector<Vec3>& pts, double tol) {
    std::vector<std::tuple<double, double, double>> exact;
    std::set<std::tuple<long long, long long, long long>> cells;
    long dup = 0;
    for (const Vec3& p : pts) {
        exact.emplace_back(p.x(), p.y(), p.z());
        const auto cell = std::make_tuple(std::llround(p.x() / tol), std::llround(p.y() / tol), std::llround(p.z() / tol));
        dup += !cells.insert(cell).second;
    }
    std::sort(exact.begin(), exact.end());
    dup += std::adjacent_find(exact.begin(), exact.end()) != exact.end();
    return dup;
}

bool selfIntersects(const TriMesh& m) {
    using K = CGAL::Exact_predicates_inexact_constructions_kernel;
    using SM = CGAL::Surface_mesh<K::Point_3>;
    SM sm;
    std::vector<SM::Vertex_index> vi;
    for (const Vec3& p : m.points) vi.push_back(sm.add_vertex(K::Point_3(p.x(), p.y(), p.z())));
    for (const Tri& t : m.faces) {
        if (sm.add_face(vi[t[0]], vi[t[1]], vi[t[2]]) == SM::null_face()) {
            ADD_FAILURE() << "Surface_mesh refused a face (non-manifold)";
            return true;
        }
    }
    return CGAL::Polygon_mesh_processing::does_self_intersect(sm);
}

struct EpsCase {
    const char* shape;
    double eps;
    int analysisLevel;
};

std::string caseName(const ::testing::TestParamInfo<EpsCase>& info) {
    std::string e = std::to_string(info.param.eps);
    e.erase(e.find_last_not_of('0') + 1);
    std::replace(e.begin(), e.end(), '.', '_');
    return std::string(info.param.shape) + "_eps" + e;
}

}  // namespace

// Test 1: the sampling is an eps-sampling (checked independently at a finer level) and its
// triangulation is a valid closed surface mesh.
class EpsSamplingCase : public ::testing::TestWithParam<EpsCase> {};

TEST_P(EpsSamplingCase, IsEpsSamplingAndTriangulationIsClosedOutwardAndEmbedded) {
    const EpsCase c = GetParam();
    const AxisRun& run = axisOf(c.shape);
    const double D = run.surface->diameter();

    auto t0 = Clock::now();
    const EpsSampling eps = sample(run, c.eps);
    const double tSample = secondsSince(t0);
    t0 = Clock::now();
    const EpsAnalysis an = analyzeEpsSampling(*run.surface, eps, *run.lfs, c.analysisLevel);
    const double tAnalysis = secondsSince(t0);
    std::printf("%s eps = %.2f: %zu samples, %zu triangles, max depth %d, capped %ld, thin %ld; sampling %.2f s; "
                "analysis at level %d (%zu points) %.2f s: ratio max %.4f q50 %.4f q90 %.4f q99 %.4f, violations %ld\n",
                c.shape, c.eps, eps.samples.size(), eps.triangles.size(), eps.maxDepth, eps.depthCapped,
                eps.discarded, tSample, c.analysisLevel, an.points.size(), tAnalysis, an.maxRatio, an.q50, an.q90,
                an.q99, an.violations);
    EXPECT_EQ(eps.eps, c.eps);
    EXPECT_EQ(eps.depthCapped, 0);
    EXPECT_EQ(an.violations, 0);
    EXPECT_LT(an.maxRatio, c.eps);
    EXPECT_LE(an.q50, an.q90);
    EXPECT_LE(an.q90, an.q99);
    EXPECT_LE(an.q99, an.maxRatio);
    // Recompute the worst ratio from the per-point arrays: the summary is consistent.
    ASSERT_EQ(an.ratio.size(), an.points.size());
    // Excluded are exactly the points within delta of a singular EV's limit point (valence 3 or
    // >= 7, counted here from the control mesh), and only those.
    std::vector<Vec3> singular;
    const std::vector<int> val = mltest::valences(run.surface->controlMesh());
    for (int v = 0; v < int(val.size()); ++v)
        if (val[v] == 3 || val[v] >= 7) singular.push_back(run.surface->position(run.foot.vertices[v].patch,
                                                                                   run.foot.vertices[v].u,
                                                                                   run.foot.vertices[v].v));
    ASSERT_EQ(an.excluded.size(), an.points.size());
    double worst = 0;
    long excluded = 0;
    for (std::size_t i = 0; i < an.ratio.size(); ++i) {
        ASSERT_GT(an.lfs[i], 0);
        bool near = false;
        for (const Vec3& p : singular) near = near || (an.points[i] - p).norm() < eps.singularRadius;
        EXPECT_EQ(bool(an.excluded[i]), near);
        excluded += near;
        if (!near) worst = std::max(worst, an.distance[i] / an.lfs[i]);
    }
    EXPECT_EQ(excluded, an.excludedWithinDelta);
    EXPECT_DOUBLE_EQ(worst, an.maxRatio);
    // And the analysis's d(p, Q) by brute force at some of its points.
    std::mt19937 rng(7);
    std::uniform_int_distribution<std::size_t> pick(0, an.points.size() - 1);
    for (int k = 0; k < 50; ++k) {
        const std::size_t i = pick(rng);
        double d2 = 1e300;
        for (const auto& smp : eps.samples) d2 = std::min(d2, (smp.p - an.points[i]).squaredNorm());
        EXPECT_NEAR(std::sqrt(d2), an.distance[i], 1e-12 * D);
    }

    t0 = Clock::now();
    const TriMesh m = eps.mesh();
    ASSERT_EQ(m.points.size(), eps.samples.size());
    ASSERT_FALSE(m.faces.empty());
    EXPECT_EQ(checkClosedManifold(m), "");
    EXPECT_EQ(mltest::badEdgeCount(m.faces), 0);
    // Closed and without duplicated seam vertices: Euler characteristic of the control mesh.
    const MeshStatistics ctrl = computeStatistics(run.surface->controlMesh());
    EXPECT_EQ(long(m.points.size()) - long(m.faces.size()) / 2, 2 - 2 * ctrl.genus);
    EXPECT_EQ(duplicatePositions(m.points, 1e-10 * D), 0);
    long degenerate = 0;
    double minArea = 1e300;
    for (const Tri& t : m.faces) {
        const double area = 0.5 * (m.points[t[1]] - m.points[t[0]]).cross(m.points[t[2]] - m.points[t[0]]).norm();
        minArea = std::min(minArea, area);
        degenerate += t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || !(area > 1e-14 * D * D);
    }
    EXPECT_EQ(degenerate, 0) << "min area " << minArea;
    // Outward, and close to the volume of a fine uniform tessellation of the same surface.
    const double vol = signedVolume(m), volRef = signedVolume(tessellate(*run.surface, 16).mesh());
    EXPECT_GT(vol, 0);
    // The triangulation's chordal error grows as (eps lfs)^2 / lfs: the seed's samplings (about 3x
    // denser than needed) stayed within 5 %, the tight criterion's within 6.7 % at eps = 1
    // (cuboid), 1.8 % at 0.5 (torus) and 0.4 % at 0.2.
    EXPECT_NEAR(vol / volRef, 1.0, std::max(0.01, 0.1 * c.eps * c.eps));
    EXPECT_FALSE(selfIntersects(m));
    std::printf("  mesh checks %.2f s: volume %.5g (uniform level 16: %.5g), min triangle area %.3g D^2\n",
                secondsSince(t0), vol, volRef, minArea / (D * D));
}

// eps = 0.2 only where it stays cheap (bunny440 at 0.2: ~1.4 M triangles, ~45 s). Odd analysis
// levels: their points are never the dyadic sample points themselves (d = 0 proves nothing).
INSTANTIATE_TEST_SUITE_P(Shapes, EpsSamplingCase,
                         ::testing::Values(EpsCase{"eight400", 1.0, 25}, EpsCase{"eight400", 0.5, 25},
                                           EpsCase{"eight400", 0.2, 25}, EpsCase{"bunny440", 1.0, 25},
                                           EpsCase{"bunny440", 0.5, 25}, EpsCase{"torus24x12", 1.0, 25},
                                           EpsCase{"torus24x12", 0.5, 25}, EpsCase{"torus24x12", 0.2, 25},
                                           EpsCase{"cuboid", 1.0, 63}, EpsCase{"cuboid", 0.5, 63},
                                           EpsCase{"cuboid", 0.2, 63}),
                         caseName);

// Test 2: either split test (lfs(c) > 3 r / eps, or the tight one of docs/EPS_CRITERION.md)
// only gets harder as eps shrinks, so the samplings are nested: more samples, and every sample
// of the coarser one is in the finer one.
class EpsMonotone : public ::testing::TestWithParam<const char*> {};

TEST_P(EpsMonotone, SmallerEpsNeverGivesFewerSamplesAndNestsTheLargerOnes) {
    const AxisRun& run = axisOf(GetParam());
    const double D = run.surface->diameter();
    std::vector<EpsSampling> all;
    for (double e : {1.0, 0.7, 0.5, 0.35, 0.2}) {
        all.push_back(sample(run, e));
        std::printf("%s eps = %.2f: %zu samples, %zu triangles\n", GetParam(), e, all.back().samples.size(),
                    all.back().triangles.size());
    }
    for (std::size_t i = 1; i < all.size(); ++i) {
        EXPECT_GE(all[i].samples.size(), all[i - 1].samples.size()) << "eps " << all[i].eps;
        EXPECT_GE(all[i].triangles.size(), all[i - 1].triangles.size()) << "eps " << all[i].eps;
        std::vector<Vec3> fine;
        for (const auto& s : all[i].samples) fine.push_back(s.p);
        const PointIndex index(fine);
        long missing = 0;
        for (const auto& s : all[i - 1].samples) missing += !(index.nearestDistance(s.p) <= 1e-12 * D);
        EXPECT_EQ(missing, 0) << "eps " << all[i - 1].eps << " samples not in eps " << all[i].eps;
    }
    EXPECT_GT(all.back().samples.size(), all.front().samples.size());
}

INSTANTIATE_TEST_SUITE_P(Shapes, EpsMonotone, ::testing::Values("cuboid", "torus24x12"));

// Test 3: small lfs, deep recursion. Compare the mean depth of the samples in the lowest and
// the highest tenth by lfs.
class EpsDensity : public ::testing::TestWithParam<std::pair<const char*, double>> {};

TEST_P(EpsDensity, DepthIsHigherWhereLfsIsSmaller) {
    const auto [shape, e] = GetParam();
    // Depth as the measure of density is the seed's: its test depends on the sub-patch's size
    // and lfs only. The tight test also depends on where in a patch lfs is smallest, so on the
    // cuboid (patches of several sizes) the depth of the tight samplings does not order by lfs
    // (their ratios, tested above, do).
    const EpsSampling eps = sample(axisOf(shape), e, EpsCriterion::Seed);
    std::vector<std::pair<double, int>> byLfs;
    for (const auto& s : eps.samples) byLfs.emplace_back(s.lfs, s.depth);
    std::sort(byLfs.begin(), byLfs.end());
    const std::size_t n = byLfs.size(), tenth = n / 10;
    ASSERT_GT(tenth, 10u);
    double low = 0, high = 0;
    for (std::size_t i = 0; i < tenth; ++i) {
        low += byLfs[i].second;
        high += byLfs[n - 1 - i].second;
    }
    low /= double(tenth);
    high /= double(tenth);
    std::printf("%s eps = %.2f: mean depth %.3f in the lowest-lfs tenth (lfs <= %.4g), %.3f in the highest "
                "(lfs >= %.4g)\n",
                shape, e, low, byLfs[tenth - 1].first, high, byLfs[n - tenth].first);
    EXPECT_GT(low, high + 0.5);
}

INSTANTIATE_TEST_SUITE_P(Shapes, EpsDensity,
                         ::testing::Values(std::make_pair("eight400", 0.5), std::make_pair("bunny440", 1.0),
                                           std::make_pair("cuboid", 0.5)));

// Test 4: enclosingSphere's ball contains a level-64 tessellation of its sub-patch, is
// centred on the sub-patch, and is not grossly larger than the farthest point.
namespace {

struct SubTri {
    Vec2 a, b, c;
};

// Child Q (0..3) of the 1-to-4 midpoint split, numbered like EpsSampling's worklist.
SubTri child(const SubTri& t, int q) {
    const Vec2 ab = 0.5 * (t.a + t.b), bc = 0.5 * (t.b + t.c), ca = 0.5 * (t.c + t.a);
    switch (q) {
        case 0: return {t.a, ab, ca};
        case 1: return {ab, t.b, bc};
        case 2: return {ca, bc, t.c};
        default: return {ab, bc, ca};
    }
}

struct SphereReport {
    int checked = 0, outside = 0, offPatch = 0, notInside = 0, loose = 0;
    double worstExcess = -1e300;  // max (|p - c| - r) / D over the dense points
    double maxLooseness = 0; // max (r - tau) / farthest dense distance
};

void checkSphere(const LimitSurface& s, int patch, const SubTri& t, double tau, SphereReport& rep) {
    const double D = s.diameter();
    // Centre levels from the default 8 down to 1: the coarser, the more of the radius must
    // come from the Newton and edge searches rather than from the samples.
    static const int kLevels[] = {8, 4, 2, 1};
    const int level = kLevels[rep.checked % 4];
    const EnclosingSphere ball = enclosingSphere(s, patch, t.a, t.b, t.c, level, tau);
    ++rep.checked;
    // Centre on the sub-patch: the surface point of its (u, v), which lies in the sub-triangle.
    if ((s.position(patch, ball.centreUV.x(), ball.centreUV.y()) - ball.centre).norm() > 1e-12 * D) ++rep.offPatch;
    Eigen::Matrix2d M;
    M << t.b - t.a, t.c - t.a;
    const Vec2 st = M.inverse() * (ball.centreUV - t.a);
    const double tol = 1e-9;
    if (!(st.x() >= -tol && st.y() >= -tol && st.x() + st.y() <= 1 + tol)) ++rep.notInside;
    // Every point of a level-64 tessellation of the sub-patch inside the ball.
    std::vector<Vec2> dom;
    std::vector<Tri> tris;
    tessellateDomain(64, dom, tris);
    double far = 0, excess = -1e300;
    for (const Vec2& x : dom) {
        const Vec2 uv = t.a + x.x() * (t.b - t.a) + x.y() * (t.c - t.a);
        const double d = (s.position(patch, uv.x(), uv.y()) - ball.centre).norm();
        far = std::max(far, d);
        excess = std::max(excess, d - ball.radius);
    }
    rep.worstExcess = std::max(rep.worstExcess, excess / D);
    if (excess > 0) ++rep.outside;
    // Tight: the radius is the true farthest distance (plus tau), which the dense points
    // approach to second order in their spacing.
    const double looseness = (ball.radius - tau) / far;
    rep.maxLooseness = std::max(rep.maxLooseness, looseness);
    if (looseness > 1.01) ++rep.loose;
}

}  // namespace

class EnclosingSphereCheck : public ::testing::TestWithParam<const char*> {};

TEST_P(EnclosingSphereCheck, ContainsDenseSubPatchAndIsCentredOnIt) {
    const std::string name = GetParam();
    const TriMesh mesh = shapeMesh(name);
    const LimitSurface s(mesh);
    // No tau_mesh slack: the ball must hold the dense points on the strength of its Newton
    // and edge searches alone (the radius keeps only its 1e-9 relative round-off margin).
    const double tau = 0;
    std::mt19937 rng(12345);
    std::uniform_int_distribution<int> patchDist(0, s.numPatches() - 1), childDist(0, 3);
    std::uniform_real_distribution<double> unit(0, 1);
    SphereReport rep;
    const SubTri T{Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)};
    // Random dyadic sub-triangles at every depth 0..6 of random patches.
    for (int depth = 0; depth <= 6; ++depth)
        for (int i = 0; i < 40; ++i) {
            SubTri t = T;
            for (int d = 0; d < depth; ++d) t = child(t, childDist(rng));
            checkSphere(s, patchDist(rng), t, tau, rep);
        }
    // At the extraordinary corners of the patches touching them: the corner child, depth 0..6.
    std::vector<std::pair<int, int>> evCorners;
    for (int k = 0; k < s.numPatches(); ++k)
        for (int j = 0; j < 3; ++j)
            if (s.patch(k).cornerExtraordinary[j]) evCorners.emplace_back(k, j);
    std::shuffle(evCorners.begin(), evCorners.end(), rng);
    if (evCorners.size() > 16) evCorners.resize(16);
    for (const auto& [k, j] : evCorners)
        for (int depth = 0; depth <= 6; ++depth) {
            SubTri t = T;
            for (int d = 0; d < depth; ++d) t = child(t, j);  // child j keeps corner j
            checkSphere(s, k, t, tau, rep);
        }
    // Arbitrary (non-dyadic, either orientation) sub-triangles of random patches.
    auto randomUV = [&] {
        double u = unit(rng), v = unit(rng);
        if (u + v > 1) u = 1 - u, v = 1 - v;
        return Vec2(u, v);
    };
    for (int i = 0; i < 100; ++i) {
        SubTri t{randomUV(), randomUV(), randomUV()};
        const Vec2 e1 = t.b - t.a, e2 = t.c - t.a;
        if (std::abs(e1.x() * e2.y() - e1.y() * e2.x()) < 1e-3) continue;
        checkSphere(s, patchDist(rng), t, tau, rep);
    }
    std::printf("%s: %d spheres (%zu at extraordinary corners): %d with points outside (worst excess %.3g D), "
                "%d centres off the patch, %d outside the sub-triangle, radius/farthest up to %.6f\n",
                name.c_str(), rep.checked, evCorners.size() * 7, rep.outside, rep.worstExcess, rep.offPatch,
                rep.notInside, rep.maxLooseness);
    EXPECT_FALSE(evCorners.empty() && name != "torus24x12");
    EXPECT_EQ(rep.outside, 0);
    EXPECT_EQ(rep.offPatch, 0);
    EXPECT_EQ(rep.notInside, 0);
    EXPECT_EQ(rep.loose, 0);
}

INSTANTIATE_TEST_SUITE_P(Shapes, EnclosingSphereCheck, ::testing::Values("hand480", "bunny440", "cuboid", "knot640", "torus24x12"));

// Test 5: the stored samples are what they claim: on the surface at their (u, v), with the
// oracle's lfs, dyadic at their depth, and the control vertices' limit points first.
TEST(EpsSamples, StoredPositionsLfsAndDomainCoordinatesAreConsistent) {
    for (const char* name : {"eight400", "cuboid"}) {
        const AxisRun& run = axisOf(name);
        const LimitSurface& s = *run.surface;
        const double D = s.diameter();
        const EpsSampling eps = sample(run, 0.5);
        const Tessellation level1 = tessellate(s, 1);  // vertex i = limit point of control vertex i
        const int V = int(s.controlMesh().points.size());
        ASSERT_GE(eps.samples.size(), std::size_t(V));
        long badPos = 0, badLfs = 0, badUV = 0, badDyadic = 0, badCorner = 0, badDepth = 0;
        for (std::size_t i = 0; i < eps.samples.size(); ++i) {
            const EpsSample& smp = eps.samples[i];
            if (smp.patch < 0 || smp.patch >= s.numPatches() || !(smp.u >= 0 && smp.v >= 0 && smp.u + smp.v <= 1)) {
                ++badUV;
                continue;
            }
            badPos += !(s.position(smp.patch, smp.u, smp.v) == smp.p);
            badLfs += !(run.lfs->lfs(smp.p) == smp.lfs);
            badDepth += smp.depth < 0 || smp.depth > eps.maxDepth;
            const double scale = std::ldexp(1.0, smp.depth);
            badDyadic += std::floor(smp.u * scale) != smp.u * scale || std::floor(smp.v * scale) != smp.v * scale;
            if (int(i) < V) badCorner += smp.depth != 0 || (smp.p - level1.vertices[i].geom.p).norm() > 1e-9 * D;
        }
        std::printf("%s eps = 0.5: %zu samples checked\n", name, eps.samples.size());
        EXPECT_EQ(badUV, 0) << name;
        EXPECT_EQ(badPos, 0) << name;
        EXPECT_EQ(badLfs, 0) << name;
        EXPECT_EQ(badDepth, 0) << name;
        EXPECT_EQ(badDyadic, 0) << name;
        EXPECT_EQ(badCorner, 0) << name;
        // The oracle's batch query agrees with the stored values too.
        std::vector<Vec3> ps;
        for (const auto& smp : eps.samples) ps.push_back(smp.p);
        const std::vector<double> batch = run.lfs->lfs(ps);
        long badBatch = 0;
        for (std::size_t i = 0; i < ps.size(); ++i) badBatch += batch[i] != eps.samples[i].lfs;
        EXPECT_EQ(badBatch, 0) << name;
    }
}

TEST(EpsSamples, EpsOutsideZeroOneIsAnInputError) {
    const AxisRun& run = axisOf("cuboid");
    for (double e : {0.0, -1.0, 1.5, std::nan("")}) EXPECT_THROW(sample(run, e), InputError) << e;
}

// The guarantee near singular extraordinary vertices (valence 3, >= 7): with a delta-disk
// around each, sub-patches inside a disk are left unproven instead of split, the result is
// still an eps-sample everywhere outside the disks (independent check at a finer level), and
// a larger delta never needs more samples.
TEST(EpsSamples, SingularVerticesGetDeltaDisksAndTheRestIsProven) {
    const ValidatedMesh vm = loadControlMesh(asset("eight400.off"));  // 58 vertices of valence 7, 8
    const AxisRun run = runAxis(vm.mesh, 3);
    const double D = run.surface->diameter();
    EpsSamplingOptions o;
    o.eps = 0.5;
    const EpsSampling tight = computeEpsSampling(*run.surface, *run.lfs, o);
    o.singularRadius = 0.05 * D;
    const EpsSampling wide = computeEpsSampling(*run.surface, *run.lfs, o);
    EXPECT_EQ(tight.singularVertices, 58);
    EXPECT_DOUBLE_EQ(tight.singularRadius, 1000 * D * 1e-6);  // default: 1000 tau_mesh at m = 6
    EXPECT_DOUBLE_EQ(wide.singularRadius, 0.05 * D);
    EXPECT_GT(wide.unproven, 0);
    EXPECT_GE(wide.unproven, tight.unproven);
    EXPECT_LT(wide.samples.size(), tight.samples.size());
    const EpsAnalysis an = analyzeEpsSampling(*run.surface, wide, *run.lfs, 9);
    EXPECT_GT(an.excludedWithinDelta, 0);
    EXPECT_EQ(an.violations, 0) << "max ratio " << an.maxRatio;
    EXPECT_LT(an.maxRatio, o.eps);
}
