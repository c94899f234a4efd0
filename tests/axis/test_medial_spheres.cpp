// Medial spheres checked against the definition (empty, tangent twice or focal), against
// analytic shapes, and for invariance, determinism and agreement of the two radius searches.
#include "AxisTestUtil.h"
#include "medialoop/medial/ReferenceMedialAxis.h"
#include "medialoop/mesh/ControlMeshOps.h"
#include "medialoop/mesh/ShapeGenerators.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cstdio>

using namespace axistest;

namespace {

struct DefinitionReport {
    int spheres = 0, converged = 0, focal = 0, unbounded = 0, singular = 0, other = 0;
    int singularAway = 0;  // singular spheres whose foot point is not next to a valence-3 or >= 7 vertex
    double worstPenetration = 0;   // max over spheres of (r - distance to the dense samples) / D
    int notTouchingTwice = 0;      // converged spheres with no dense point near the sphere away from the foot
    int focalMismatch = 0;
};

// Every dense point of the limit surface must be outside every sphere (up to TOL), and each
// converged sphere must come near the surface again away from its foot point.
DefinitionReport checkDefinition(const AxisRun& run, int denseLevel) {
    const double D = run.surface->diameter();
    Tessellation dense = tessellate(*run.surface, denseLevel);
    std::vector<Vec3> pts;
    for (const auto& s : dense.vertices) pts.push_back(s.geom.p);
    PointIndex index(pts);
    // The touch point lies between dense samples: it is within their spacing h of one.
    double h = 0;
    for (const Tri& t : dense.triangles)
        for (int i = 0; i < 3; ++i) h = std::max(h, (pts[t[i]] - pts[t[(i + 1) % 3]]).norm());
    DefinitionReport rep;
    for (int side : {-1, 1}) {
        const auto& spheres = side < 0 ? run.spheres.inner : run.spheres.outer;
        for (std::size_t i = 0; i < spheres.size(); ++i) {
            const MedialSphere& m = spheres[i];
            const SurfaceSample& f = run.foot.vertices[i];
            ++rep.spheres;
            EXPECT_TRUE(m.centre.allFinite() && std::isfinite(m.radius));
            if (m.status == SphereStatus::Unbounded) {
                ++rep.unbounded;
                continue;
            }
            const double d = index.nearestDistance(m.centre);
            rep.worstPenetration = std::max(rep.worstPenetration, (m.radius - d) / D);
            if (m.status == SphereStatus::Converged) {
                ++rep.converged;
                // The reported touch point is on the surface, on the sphere, and not the foot point.
                const Vec3 q = run.surface->position(m.touchPatch, m.touchU, m.touchV);
                const bool onSurface = (q - m.touch).norm() < 1e-9 * D;
                const bool onSphere = std::abs((q - m.centre).norm() - m.radius) < 1e-5 * D;
                const bool away = (q - f.geom.p).norm() > 1e-6 * D;
                // And the dense surface comes that close to the sphere there too.
                const bool denseNear = index.nearestDistance(q) < h;
                if (!(onSurface && onSphere && away && denseNear)) ++rep.notTouchingTwice;
            } else if (m.status == SphereStatus::Singular) {
                ++rep.singular;
                // Independently of the eigen-analysis: a corner of the foot's patch has valence 3
                // or >= 7, and the foot point is that corner or within half the patch of it.
                const PatchInfo& info = run.surface->patch(f.patch);
                const double w[3] = {1 - f.u - f.v, f.u, f.v};
                bool next = false;
                for (int c = 0; c < 3; ++c) {
                    const int n = info.cornerValence[c];
                    next = next || ((n == 3 || n >= 7) && w[c] >= 0.5);
                }
                if (!next) ++rep.singularAway;
            } else if (m.status == SphereStatus::Focal) {
                ++rep.focal;
                const Vec3 n = f.geom.normal();
                const double k = maxCurvature(f.geom, side < 0 ? Vec3(-n) : n);
                if (!(k > 0) || std::abs(m.radius - 1.0 / k) > 1e-6 * m.radius) ++rep.focalMismatch;
            } else {
                ++rep.other;
            }
        }
    }
    std::printf("spheres %d: converged %d, focal %d, singular %d, unbounded %d, other %d; worst penetration %.3g D; "
                "bad second touch %d; focal mismatch %d\n",
                rep.spheres, rep.converged, rep.focal, rep.singular, rep.unbounded, rep.other, rep.worstPenetration,
                rep.notTouchingTwice, rep.focalMismatch);
    return rep;
}

}  // namespace

class DefinitionCheck : public ::testing::TestWithParam<const char*> {};

TEST_P(DefinitionCheck, SpheresAreEmptyAndTouchTwiceOrAreFocal) {
    const ValidatedMesh vm = loadControlMesh(asset(GetParam()));
    const AxisRun run = runAxis(vm.mesh, 4);
    const DefinitionReport rep = checkDefinition(run, 32);
    // No dense point inside any sphere beyond 5e-5 D (50 tau_mesh): measured 1.0e-5 D on
    // hand480 and 2.2e-5 D on eight400, from shallow valleys of the distance that the
    // level-16 start values resolve only approximately.
    EXPECT_LT(rep.worstPenetration, 5e-5);
    EXPECT_EQ(rep.notTouchingTwice, 0);
    EXPECT_EQ(rep.focalMismatch, 0);
    EXPECT_EQ(rep.other, 0);
    EXPECT_EQ(rep.singularAway, 0);
    EXPECT_GT(rep.singular, 0);  // both meshes have valence-7+ vertices
    EXPECT_GT(rep.converged, rep.spheres / 2);
}

INSTANTIATE_TEST_SUITE_P(CgalMeshes, DefinitionCheck, ::testing::Values("hand480.off", "eight400.off"));

TEST(MedialSpheres, AdaptiveStartGridsKeepTheDefinition) {
    // One Loop step: the same limit surface over four times the patches, each a quarter of the
    // size, so many start grids drop below l' = 16 (PatchSampleGrid's sag target). The spheres
    // must stay empty and touch twice, checked against the same dense reference as above.
    const TriMesh refined = loopRefine(loadControlMesh(asset("hand480.off")).mesh, 1);
    const AxisRun run = runAxis(refined, 2);
    const PatchSampleGrid& grid = run.bvh->grid();
    int belowCap = 0;
    for (int k = 0; k < int(grid.positions.size()); ++k) belowCap += grid.domain(k).level < grid.level;
    std::printf("adaptive start grids: %d of %zu patches below l' = %d\n", belowCap, grid.positions.size(), grid.level);
    EXPECT_GT(belowCap, int(grid.positions.size()) / 5);  // measured 533 of 1792
    const DefinitionReport rep = checkDefinition(run, 16);
    EXPECT_LT(rep.worstPenetration, 5e-5);
    EXPECT_EQ(rep.notTouchingTwice, 0);
    EXPECT_EQ(rep.focalMismatch, 0);
    EXPECT_EQ(rep.other, 0);
    EXPECT_GT(rep.converged, rep.spheres / 2);
}

TEST(MedialSpheres, SphereLikeSurface) {
    // Every point of a near-sphere is almost equidistant from the centre, so certifying an
    // inner ball empty touches most of the surface: a coarse start-value grid keeps it cheap.
    MedialSphereOptions o;
    o.startLevel = 4;
    o.nearFocalAccuracy = 1e-3;  // without it the EV radii come out 0.80, above the empty ball
    const TriMesh ico = makeIcosphere(4);
    const AxisRun run = runAxis(ico, 1, o);
    std::vector<int> valence(ico.points.size(), 0);
    for (const Tri& t : ico.faces)
        for (int v : t) ++valence[v];
    int unbounded = 0;
    for (const auto& m : run.spheres.outer) {
        unbounded += m.status == SphereStatus::Unbounded;
        EXPECT_TRUE(m.centre.allFinite() && std::isfinite(m.radius));
    }
    // The Loop surface is pointier at its 12 valence-5 limit points (normal curvature about
    // 1.3 there, 1.0 elsewhere), so the spheres at those foot points are smaller: they are
    // held to their own, wider band. The definition check proves all of them right.
    double maxOff = 0, minR = 1e9, maxR = 0, maxOffEv = 0, minREv = 1e9;
    for (std::size_t i = 0; i < run.spheres.inner.size(); ++i) {
        const MedialSphere& m = run.spheres.inner[i];
        const bool ev = i < ico.points.size() && valence[i] != 6;
        (ev ? maxOffEv : maxOff) = std::max(ev ? maxOffEv : maxOff, m.centre.norm());
        (ev ? minREv : minR) = std::min(ev ? minREv : minR, m.radius);
        maxR = std::max(maxR, m.radius);
    }
    std::printf("icosphere: %d of %zu outer unbounded; inner centres within %.4f of 0 (%.4f at the valence-5 "
                "vertices), radii [%.4f, %.4f] (min %.4f at the valence-5 vertices)\n",
                unbounded, run.spheres.outer.size(), maxOff, maxOffEv, minR, maxR, minREv);
    EXPECT_EQ(unbounded, int(run.spheres.outer.size()));
    EXPECT_LT(maxOff, 0.15);
    EXPECT_GE(minR, 0.85);
    EXPECT_LE(maxR, 1.0);
    // 1 / 1.3 = 0.77: the near-focal bound finds them there (0.789; 0.80 before it, too large).
    EXPECT_LT(maxOffEv, 0.23);
    EXPECT_GE(minREv, 0.76);
    // And no larger than the largest ball empty of 163k exact limit points (independent code).
    const PointSetBalls limit(loopLimitPoints(ico, 100000).points);
    for (std::size_t i = 0; i < ico.points.size(); ++i) {
        if (valence[i] == 6) continue;
        const MedialSphere& m = run.spheres.inner[i];
        const Vec3 p = run.foot.vertices[i].geom.p, d = -run.foot.vertices[i].geom.normal();
        EXPECT_LT(m.radius, 1.002 * limit.largestTangentBall(p, d, 2.0)) << "EV " << i;
    }
    EXPECT_TRUE(run.axis.outer.triangles.empty());
    // Unbounded spheres never reach the lfs; the inner soup lies within the cloud's radius of
    // the centre and holds each foot point's own medial point, which brackets lfs.
    const double cloud = std::max(maxOff, maxOffEv);
    for (std::size_t i = 0; i < run.foot.vertices.size(); i += 7) {
        const Vec3 p = run.foot.vertices[i].geom.p;
        const double l = run.lfs->lfs(p);
        EXPECT_LE(l, run.spheres.inner[i].radius + 1e-9);
        EXPECT_GE(l, p.norm() - cloud - 1e-9);
    }
}

TEST(MedialSpheres, Torus128x64) {
    MedialSphereOptions o;
    o.startLevel = 4;
    const AxisRun run = runAxis(makeTorus(3, 1, 128, 64), 1, o);
    double maxRadial = 0, maxZ = 0, minLfs = 1e9, maxLfs = 0;
    for (const auto& m : run.spheres.inner) {
        // Touching twice, or curvature-limited: the cross-section is nearly a circle.
        EXPECT_TRUE(m.status == SphereStatus::Converged || m.status == SphereStatus::Focal);
        maxRadial = std::max(maxRadial, std::abs(std::hypot(m.centre.x(), m.centre.y()) - 3.0));
        maxZ = std::max(maxZ, std::abs(m.centre.z()));
    }
    for (const auto& f : run.foot.vertices) {
        const double l = run.lfs->lfs(f.geom.p);
        minLfs = std::min(minLfs, l);
        maxLfs = std::max(maxLfs, l);
    }
    std::printf("torus: inner medial points within %.5f of the circle r=3, |z| <= %.5f; lfs in [%.5f, %.5f]\n",
                maxRadial, maxZ, minLfs, maxLfs);
    EXPECT_LT(maxRadial, 0.01);
    EXPECT_LT(maxZ, 0.005);
    EXPECT_GE(minLfs, 0.99);
    EXPECT_LE(maxLfs, 1.0);
}

namespace {
// How strongly the radius reacts to an error in the second touch point (seed Eq. 5.2).
double radiusGain(const MedialSphere& m, const SurfaceSample& foot, int side) {
    if (m.status != SphereStatus::Converged) return 1.0;
    const Vec3 n = foot.geom.normal() * double(side), w = m.touch - foot.geom.p;
    return (w - m.radius * n).norm() / std::max(std::abs(n.dot(w)), 1e-300);
}
}  // namespace

TEST(MedialSpheres, ScaleAndTranslationEquivariance) {
    const ValidatedMesh vm = loadControlMesh(asset("eight400.off"));
    // x1024 is exact in binary floating point: with every tolerance relative to D, the whole
    // computation must scale bit for bit. x1000 and a translation change the rounding, which
    // the radius amplifies by its gain (seed ch. 5.1.1).
    TriMesh pow2 = vm.mesh, scaled = vm.mesh, moved = vm.mesh;
    const Vec3 shift(10.0, -3.0, 7.5);
    for (Vec3& p : pow2.points) p *= 1024.0;
    for (Vec3& p : scaled.points) p *= 1000.0;
    for (Vec3& p : moved.points) p += shift;
    const AxisRun a = runAxis(vm.mesh, 2), e = runAxis(pow2, 2), b = runAxis(scaled, 2), c = runAxis(moved, 2);
    const double D = a.surface->diameter(), tau = 1e-6 * D;
    int compared = 0, statusFlips = 0;
    double worstScale = 0, worstShift = 0;
    for (std::size_t i = 0; i < a.spheres.inner.size(); ++i)
        for (int side : {-1, 1}) {
            auto pick = [&](const AxisRun& r) -> const MedialSphere& {
                return side > 0 ? r.spheres.outer[i] : r.spheres.inner[i];
            };
            const MedialSphere &ma = pick(a), &me = pick(e), &mb = pick(b), &mc = pick(c);
            EXPECT_EQ(ma.status, me.status);
            EXPECT_EQ(me.radius, ma.radius * 1024.0);
            EXPECT_TRUE(me.centre == ma.centre * 1024.0);
            EXPECT_EQ(ma.status == SphereStatus::Unbounded, mb.status == SphereStatus::Unbounded);
            EXPECT_EQ(ma.status == SphereStatus::Unbounded, mc.status == SphereStatus::Unbounded);
            if (ma.status == SphereStatus::Unbounded) continue;
            ++compared;
            if (ma.status != mb.status || ma.status != mc.status) {
                ++statusFlips;
                continue;
            }
            const double allowed = 30 * tau * (1 + radiusGain(ma, a.foot.vertices[i], side));
            const double errScale = std::abs(mb.radius / 1000.0 - ma.radius);
            const double errShift = (mc.centre - shift - ma.centre).norm();
            EXPECT_LT(errScale, allowed) << "sphere " << i << " side " << side;
            EXPECT_LT(errShift, allowed) << "sphere " << i << " side " << side;
            worstScale = std::max(worstScale, errScale / allowed * 30);
            worstShift = std::max(worstShift, errShift / allowed * 30);
        }
    std::printf("x1000: worst radius change %.2f tau (1 + |grad R|); shift: worst centre change %.2f tau (1 + |grad R|); "
                "%d of %d statuses flipped focal/converged\n",
                worstScale, worstShift, statusFlips, compared);
    EXPECT_LT(statusFlips, compared / 100 + 1);
    EXPECT_GT(compared, 1000);
    for (std::size_t i = 0; i < a.foot.vertices.size(); i += 7) {
        const Vec3 p = a.foot.vertices[i].geom.p;
        const double la = a.lfs->lfs(p);
        EXPECT_EQ(e.lfs->lfs(p * 1024.0), la * 1024.0);
        // lfs inherits the medial points' rounding: within 10 tau_mesh.
        EXPECT_NEAR(b.lfs->lfs(p * 1000.0) / 1000.0, la, 10 * tau);
        EXPECT_NEAR(c.lfs->lfs(p + shift), la, 10 * tau);
    }
}

TEST(MedialSpheres, BisectionAndShrinkingBallAgree) {
    const ValidatedMesh vm = loadControlMesh(asset("eight400.off"));
    MedialSphereOptions fast, seed;
    seed.search = RadiusSearch::Bisection;
    LimitSurface surface(vm.mesh);
    PatchBvh bvh(surface, fast.startLevel);
    Tessellation foot = tessellate(surface, 2);
    const double tau = surface.diameter() * 1e-6;
    int compared = 0, differ = 0;
    double worst = 0;
    for (std::size_t i = 0; i < foot.vertices.size(); i += 3)
        for (int side : {-1, 1}) {
            const MedialSphere a = growMedialSphere(surface, bvh, foot.vertices[i], side, fast);
            const MedialSphere b = growMedialSphere(surface, bvh, foot.vertices[i], side, seed);
            EXPECT_EQ(a.status == SphereStatus::Unbounded, b.status == SphereStatus::Unbounded);
            if (a.status == SphereStatus::Unbounded) continue;
            ++compared;
            // The radius is as well defined as the second touch point allows (seed Eq. 5.2):
            // compare in units of tau (1 + |grad_q R|).
            const Vec3 p = foot.vertices[i].geom.p, n = foot.vertices[i].geom.normal() * double(side);
            const Vec3 w = b.touch - p;
            const double gain =
                b.status == SphereStatus::Converged ? (w - b.radius * n).norm() / std::max(std::abs(n.dot(w)), 1e-300) : 1.0;
            const double d = std::abs(a.radius - b.radius) / (1 + gain);
            worst = std::max(worst, d);
            differ += d > 10 * tau;
        }
    std::printf("bisection vs shrinking ball: %d spheres, worst radius difference %.3g tau (1 + |grad R|)\n", compared, worst / tau);
    EXPECT_EQ(differ, 0);
    EXPECT_GT(compared, 100);
}

// Starting the shrinking ball from the previous foot point's sphere (what the batch search
// does) gives the sphere of a start from r0: same status, radius within 10 tau (1 + |grad R|),
// in fewer radius steps; and a far-away or unrelated neighbour is harmless.
TEST(MedialSpheres, NeighbourStartKeepsTheSphereAndSavesSteps) {
    const ValidatedMesh vm = loadControlMesh(asset("eight400.off"));
    MedialSphereOptions o;
    LimitSurface surface(vm.mesh);
    PatchBvh bvh(surface, o.startLevel);
    Tessellation foot = tessellate(surface, 4);
    const double tau = surface.diameter() * 1e-6;
    const int n = int(foot.vertices.size());
    int compared = 0, differ = 0, seededSteps = 0, plainSteps = 0;
    double worst = 0;
    for (int i = 1; i < n; i += 5)
        for (int side : {-1, 1}) {
            const MedialSphere prev = growMedialSphere(surface, bvh, foot.vertices[i - 1], side, o);
            const MedialSphere far = growMedialSphere(surface, bvh, foot.vertices[(i + n / 2) % n], side, o);
            const MedialSphere plain = growMedialSphere(surface, bvh, foot.vertices[i], side, o);
            for (const MedialSphere* nb : {&prev, &far}) {
                const MedialSphere seeded = growMedialSphere(surface, bvh, foot.vertices[i], side, o, nb);
                ASSERT_EQ(seeded.status, plain.status) << "foot " << i << " side " << side;
                if (plain.status == SphereStatus::Unbounded) continue;
                ++compared;
                const Vec3 p = foot.vertices[i].geom.p, nrm = foot.vertices[i].geom.normal() * double(side);
                const Vec3 w = plain.touch - p;
                const double gain = plain.status == SphereStatus::Converged
                                        ? (w - plain.radius * nrm).norm() / std::max(std::abs(nrm.dot(w)), 1e-300)
                                        : 1.0;
                const double d = std::abs(seeded.radius - plain.radius) / (1 + gain);
                worst = std::max(worst, d);
                differ += d > 10 * tau;
                // Never below the medial radius by more than the certification's tau.
                EXPECT_GE(seeded.radius, plain.radius - 2 * tau * (1 + gain));
                if (nb == &prev) seededSteps += seeded.iterations, plainSteps += plain.iterations;
            }
        }
    std::printf("neighbour start: %d spheres, worst radius difference %.3g tau (1 + |grad R|), radius steps %d -> %d\n",
                compared, worst / tau, plainSteps, seededSteps);
    EXPECT_EQ(differ, 0);
    EXPECT_GT(compared, 200);
    EXPECT_LT(seededSteps, plainSteps);
}

TEST(MedialSpheres, SameResultWithOneOrTwoThreads) {
    const ValidatedMesh vm = loadControlMesh(asset("hand480.off"));
    auto run = [&](int threads) {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
        return runAxis(vm.mesh, 3);
    };
    const AxisRun one = run(1), two = run(2);
    ASSERT_EQ(one.spheres.inner.size(), two.spheres.inner.size());
    for (std::size_t i = 0; i < one.spheres.inner.size(); ++i) {
        // Bit-identical: same centre, radius and status.
        EXPECT_EQ(one.spheres.inner[i].radius, two.spheres.inner[i].radius);
        EXPECT_EQ(one.spheres.outer[i].radius, two.spheres.outer[i].radius);
        EXPECT_TRUE(one.spheres.inner[i].centre == two.spheres.inner[i].centre);
        EXPECT_EQ(one.spheres.outer[i].status, two.spheres.outer[i].status);
    }
}
