// The replay of a medial sphere's radius search (medial/SphereGrowthTrace.h) checked against
// the search it records and against the sphere's definition: on the 24 x 12 torus, for both
// sides and both searches, the traced sphere is the untraced one bit for bit, the shrinking
// ball's radii fall by at least tau a step, every forcing point is a surface point inside the
// ball it rejected (and not inside the next one), the bisection's bracket narrows around its
// probes, and the last ball holds no point of a fine tessellation.
#include "axis/AxisTestUtil.h"
#include "medialoop/base/Geometry.h"
#include "medialoop/medial/SphereGrowthTrace.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>

using namespace axistest;

namespace {

constexpr int kDenseLevel = 24;  // the brute-force emptiness check's tessellation

struct Fixture {
    std::unique_ptr<LimitSurface> surface;
    std::unique_ptr<PatchBvh> bvh;
    Tessellation foot;
    std::unique_ptr<PointIndex> dense;
};

const Fixture& torus() {
    static const Fixture f = [] {
        Fixture x;
        x.surface = std::make_unique<LimitSurface>(makeTorus(3, 1, 24, 12));
        x.bvh = std::make_unique<PatchBvh>(*x.surface, MedialSphereOptions{}.startLevel);
        x.foot = tessellate(*x.surface, 2);
        std::vector<Vec3> pts;
        for (const SurfaceSample& s : tessellate(*x.surface, kDenseLevel).vertices) pts.push_back(s.geom.p);
        x.dense = std::make_unique<PointIndex>(pts);
        return x;
    }();
    return f;
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool sameBits(const Vec3& a, const Vec3& b) { return sameBits(a.x(), b.x()) && sameBits(a.y(), b.y()) && sameBits(a.z(), b.z()); }

void expectSameSphere(const MedialSphere& a, const MedialSphere& b) {
    EXPECT_TRUE(sameBits(a.radius, b.radius)) << a.radius << " vs " << b.radius;
    EXPECT_TRUE(sameBits(a.centre, b.centre));
    EXPECT_TRUE(sameBits(a.touch, b.touch));
    EXPECT_EQ(a.touchPatch, b.touchPatch);
    EXPECT_TRUE(sameBits(a.touchU, b.touchU) && sameBits(a.touchV, b.touchV));
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.iterations, b.iterations);
    EXPECT_EQ(a.closestPointCalls, b.closestPointCalls);
}

// Foot points spread over the torus: outer equator, inner equator, top, in between.
std::vector<int> feet(const Tessellation& foot) {
    std::vector<int> out;
    for (int i = 0; i < int(foot.vertices.size()); i += 37) out.push_back(i);
    return out;
}

// The near-foot bound's ball touches the surface at its point, next to the foot point (within
// the ball's radius of it: a second touch point, not a far one).
void expectNearFootTouch(const SphereGrowthTrace& t, const MedialSphere& m, double D) {
    EXPECT_NEAR((t.nearFootPoint - m.centre).norm(), m.radius, 1e-9 * D);
    EXPECT_LT((t.nearFootPoint - t.foot).norm(), m.radius);
    EXPECT_GT((t.nearFootPoint - t.foot).norm(), 0.0);
}

class SphereGrowthTrace_ : public ::testing::TestWithParam<RadiusSearch> {};

TEST_P(SphereGrowthTrace_, TracedSphereIsTheUntracedOne) {
    const Fixture& f = torus();
    MedialSphereOptions o;
    o.search = GetParam();
    for (int i : feet(f.foot))
        for (int side : {-1, 1}) {
            SCOPED_TRACE("foot " + std::to_string(i) + " side " + std::to_string(side));
            const MedialSphere plain = growMedialSphere(*f.surface, *f.bvh, f.foot.vertices[i], side, o);
            SphereGrowthTrace trace;
            const MedialSphere traced = growMedialSphere(*f.surface, *f.bvh, f.foot.vertices[i], side, o, nullptr, &trace);
            expectSameSphere(traced, plain);
            expectSameSphere(trace.result, plain);
            EXPECT_EQ(trace.side, side);
            EXPECT_EQ(trace.search, o.search);
            EXPECT_TRUE(sameBits(trace.foot, f.foot.vertices[i].geom.p));
            ASSERT_FALSE(trace.steps.empty());
        }
}

TEST_P(SphereGrowthTrace_, StepsShrinkOntoAnEmptyBall) {
    const Fixture& f = torus();
    const double D = f.surface->diameter();
    MedialSphereOptions o;
    o.search = GetParam();
    int bounded = 0, shrinks = 0, nearFoot = 0;
    for (int i : feet(f.foot))
        for (int side : {-1, 1}) {
            SCOPED_TRACE("foot " + std::to_string(i) + " side " + std::to_string(side));
            SphereGrowthTrace t;
            growMedialSphere(*f.surface, *f.bvh, f.foot.vertices[i], side, o, nullptr, &t);
            const MedialSphere& m = t.result;
            EXPECT_NEAR(t.tau, tauMesh(D, o.tolExp), 0.0);
            EXPECT_NEAR(t.direction.norm(), 1.0, 1e-12);
            EXPECT_LT((t.direction - double(side) * f.foot.vertices[i].geom.normal()).norm(), 1e-12);
            for (std::size_t k = 0; k < t.steps.size(); ++k) {
                const SphereGrowthStep& s = t.steps[k];
                EXPECT_LT((s.centre - (t.foot + s.radius * t.direction)).norm(), 1e-12 * D);
                if (!s.hit) continue;
                ++shrinks;
                // The forcing point is on the limit surface, inside the ball it rejected.
                EXPECT_LT((f.surface->position(s.patch, s.u, s.v) - s.point).norm(), 1e-9 * D) << "step " << k;
                EXPECT_LT((s.point - s.centre).norm(), s.radius - t.tau + 1e-12 * D) << "step " << k;
                // ... and not inside the next ball, which the tangent ball through it bounds.
                if (o.search == RadiusSearch::ShrinkingBall && k + 1 < t.steps.size()) {
                    const SphereGrowthStep& next = t.steps[k + 1];
                    EXPECT_GE((s.point - next.centre).norm(), next.radius * (1 - 1e-9)) << "step " << k;
                }
            }
            if (o.search == RadiusSearch::ShrinkingBall) {
                EXPECT_EQ(t.steps.front().radius, t.initialRadius);
                for (std::size_t k = 1; k < t.steps.size(); ++k)
                    EXPECT_LE(t.steps[k].radius, t.steps[k - 1].radius - t.tau) << "step " << k;
                // Stopped at the first empty ball: every step but the last was rejected.
                for (std::size_t k = 0; k + 1 < t.steps.size(); ++k) EXPECT_TRUE(t.steps[k].hit) << "step " << k;
                if (m.status != SphereStatus::IterationCap) {
                    EXPECT_FALSE(t.steps.back().hit);
                    EXPECT_EQ(int(t.steps.size()), m.iterations + 1);
                    if (t.nearFootBound) {
                        // The near-foot bound replaced the last ball by a smaller tangent ball
                        // through a surface point next to the foot point, which it touches.
                        ++nearFoot;
                        EXPECT_TRUE(sameBits(t.nearFootRadius, m.radius));
                        EXPECT_LT(m.radius, t.steps.back().radius);
                        expectNearFootTouch(t, m, D);
                    } else if (m.status != SphereStatus::Unbounded) {
                        EXPECT_TRUE(sameBits(t.steps.back().radius, m.radius));
                        EXPECT_TRUE(sameBits(t.steps.back().centre, m.centre));
                    }
                }
            } else {
                // Bisection: each probe halves the bracket it was taken from, the bracket only narrows.
                double lower = 0, upper = t.initialRadius;
                for (std::size_t k = 0; k < t.steps.size(); ++k) {
                    const SphereGrowthStep& s = t.steps[k];
                    EXPECT_DOUBLE_EQ(s.radius, 0.5 * (lower + upper)) << "step " << k;
                    EXPECT_EQ(s.hit ? s.upper : s.lower, s.radius) << "step " << k;
                    EXPECT_EQ(s.hit ? s.lower : s.upper, s.hit ? lower : upper) << "step " << k;
                    lower = s.lower, upper = s.upper;
                }
                if (t.nearFootBound) {
                    ++nearFoot;
                    EXPECT_TRUE(sameBits(t.nearFootRadius, m.radius));
                    EXPECT_LT(m.radius, t.steps.back().lower);
                    expectNearFootTouch(t, m, D);
                } else if (m.status != SphereStatus::Unbounded) {
                    EXPECT_TRUE(sameBits(m.radius, t.steps.back().lower));
                }
            }
            if (m.status == SphereStatus::Unbounded) continue;
            ++bounded;
            // The final ball is empty: no point of a fine tessellation inside it beyond tau
            // (plus the dense samples' own round-off).
            EXPECT_GE(f.dense->nearestDistance(m.centre), m.radius - 2 * t.tau - 1e-9 * D);
            // and maximal: the touch point (or the foot point when focal) is on its boundary.
            if (m.status == SphereStatus::Converged || m.status == SphereStatus::Focal) {
                EXPECT_NEAR((m.touch - m.centre).norm(), m.radius, 4 * t.tau + 1e-9 * D);
            }
        }
    std::printf("%s: %d bounded spheres, %d rejected balls, %d decided by the near-foot bound\n",
                o.search == RadiusSearch::ShrinkingBall ? "shrinking ball" : "bisection", bounded, shrinks, nearFoot);
    EXPECT_GT(bounded, 10);
    EXPECT_GT(shrinks, 10) << "the traces must show the search at work";
}

INSTANTIATE_TEST_SUITE_P(Searches, SphereGrowthTrace_,
                         ::testing::Values(RadiusSearch::ShrinkingBall, RadiusSearch::Bisection),
                         [](const auto& info) {
                             return std::string(info.param == RadiusSearch::ShrinkingBall ? "ShrinkingBall" : "Bisection");
                         });

// A neighbour's touch point starts the shrinking ball below the bound of Eq. (3.11); the trace
// says so and starts there, and the sphere is still the untraced one.
TEST(SphereGrowthTrace, StartsFromTheNeighboursTouchPoint) {
    const Fixture& f = torus();
    MedialSphereOptions o;
    int fromNeighbour = 0;
    std::size_t seededSteps = 0, plainSteps = 0;
    for (int i : feet(f.foot)) {
        const int j = i + 1 < int(f.foot.vertices.size()) ? i + 1 : i - 1;
        const MedialSphere nb = growMedialSphere(*f.surface, *f.bvh, f.foot.vertices[j], -1, o);
        SphereGrowthTrace plainTrace, t;
        growMedialSphere(*f.surface, *f.bvh, f.foot.vertices[i], -1, o, nullptr, &plainTrace);
        const MedialSphere seeded = growMedialSphere(*f.surface, *f.bvh, f.foot.vertices[i], -1, o, &nb, &t);
        expectSameSphere(seeded, growMedialSphere(*f.surface, *f.bvh, f.foot.vertices[i], -1, o, &nb));
        EXPECT_EQ(t.steps.front().radius, t.initialRadius);
        if (t.start != GrowthStart::Neighbour) continue;
        ++fromNeighbour;
        EXPECT_LT(t.initialRadius, plainTrace.initialRadius);
        seededSteps += t.steps.size();
        plainSteps += plainTrace.steps.size();
    }
    EXPECT_GT(fromNeighbour, 0);
    EXPECT_LT(seededSteps, plainSteps) << "a neighbour's start saves steps";
}

}  // namespace
