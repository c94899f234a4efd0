// The emptiness check that the benchmarks run on the large meshes, against a brute-force
// nearest-sample reference and against spheres made too large on purpose.
#include "AxisTestUtil.h"
#include "medialoop/base/Errors.h"
#include "medialoop/medial/SphereEmptiness.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace axistest;

namespace {

// The worst penetration, brute force: every sample against every bounded sphere.
double bruteForceWorst(const AxisRun& run, int denseLevel) {
    const Tessellation dense = tessellate(*run.surface, denseLevel);
    const double D = run.surface->diameter();
    double worst = 0;
    for (const auto* side : {&run.spheres.inner, &run.spheres.outer})
        for (const MedialSphere& m : *side) {
            if (m.status == SphereStatus::Unbounded) continue;
            double d2 = INFINITY;
            for (const SurfaceSample& s : dense.vertices) d2 = std::min(d2, (s.geom.p - m.centre).squaredNorm());
            worst = std::max(worst, (m.radius - std::sqrt(d2)) / D);
        }
    return worst;
}

}  // namespace

TEST(SphereEmptiness, MatchesBruteForceAndPassesOnTheSearchsSpheres) {
    const AxisRun& run = sharedAxis("eight400", 2);
    const SphereEmptinessReport rep = checkSphereEmptiness(*run.surface, run.spheres, 12, 5e-5);
    std::printf("eight400 l=2: %ld spheres, %ld samples, worst penetration %.3g D\n", rep.spheresChecked, rep.densePoints,
                rep.worstPenetration);
    EXPECT_NEAR(rep.worstPenetration, bruteForceWorst(run, 12), 1e-15);
    EXPECT_EQ(rep.penetrating, 0);
    long bounded = 0;
    for (const auto* side : {&run.spheres.inner, &run.spheres.outer})
        for (const MedialSphere& m : *side) bounded += m.status != SphereStatus::Unbounded;
    EXPECT_EQ(rep.spheresChecked, bounded);
    EXPECT_EQ(rep.densePoints, long(tessellate(*run.surface, 12).vertices.size()));
}

TEST(SphereEmptiness, FindsSpheresGrownPastTheSurface) {
    const AxisRun& run = sharedAxis("eight400", 2);
    const double D = run.surface->diameter();
    MedialSpheres grown = run.spheres;
    // Three converged inner spheres, 1 % of D larger about the same centre: the surface point
    // they touched is now 0.01 D inside, and a level-12 sample is near it.
    int changed = 0;
    for (MedialSphere& m : grown.inner)
        if (m.status == SphereStatus::Converged && changed < 3) m.radius += 0.01 * D, ++changed;
    ASSERT_EQ(changed, 3);
    const SphereEmptinessReport rep = checkSphereEmptiness(*run.surface, grown, 12, 5e-5);
    EXPECT_EQ(rep.penetrating, 3);
    EXPECT_GT(rep.worstPenetration, 0.009);
    EXPECT_LE(rep.worstPenetration, 0.01 + 1e-9);
}

TEST(SphereEmptiness, RejectsBadParameters) {
    const AxisRun& run = sharedAxis("eight400", 2);
    EXPECT_THROW(checkSphereEmptiness(*run.surface, run.spheres, 0, 5e-5), InputError);
    EXPECT_THROW(checkSphereEmptiness(*run.surface, run.spheres, 4, std::nan("")), InputError);
}
