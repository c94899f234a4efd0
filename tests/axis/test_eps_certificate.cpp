// The eps certificate (sampling/EpsCertificate.h) against the definition: a point set it
// certifies has no surface point with d(p, Q) >= eps lfs(p) (checked on a dense independent
// tessellation), and every violation it reports is one (checked by brute force); it certifies
// what the tight eps-sampling proved by construction.
#include "AxisTestUtil.h"
#include "medialoop/base/Errors.h"
#include "medialoop/sampling/EpsAnalysis.h"
#include "medialoop/sampling/EpsCertificate.h"
#include "medialoop/sampling/EpsSampling.h"

#include <gtest/gtest.h>

#include <cstdio>

using namespace axistest;

namespace {

constexpr int kFootLevel = 3;

std::vector<Vec3> verticesOf(const Tessellation& t) {
    std::vector<Vec3> out;
    for (const auto& v : t.vertices) out.push_back(v.geom.p);
    return out;
}

EpsSampling asSampling(const std::vector<Vec3>& q, double eps, double delta) {
    EpsSampling s;
    s.eps = eps;
    s.singularRadius = delta;
    for (const Vec3& p : q) s.samples.push_back({0, 0, 0, p, 0, 0.0});
    return s;
}

}  // namespace

// The torus has no extraordinary vertex, so the certificate speaks for every surface point.
// A uniform level-3 tessellation's vertices reach a largest measured ratio m: at eps = 1.5 m
// they must be certified; at eps = 0.8 m they are not an eps-sample, and the certificate must
// say so with violations that are real.
TEST(EpsCertificate, UniformTessellationOfTheTorusBothWays) {
    const AxisRun& run = sharedAxis("torus", kFootLevel);
    const std::vector<Vec3> q = verticesOf(tessellate(*run.surface, 3));
    const EpsAnalysis probe = analyzeEpsSampling(*run.surface, asSampling(q, 1, 0), *run.lfs, 33);
    const double m = probe.maxRatio;
    ASSERT_GT(m, 0.05);
    ASSERT_LT(m, 0.6);

    EpsCertificateOptions o;
    o.eps = 1.5 * m;
    const EpsCertificate pass = certifyEpsSample(*run.surface, *run.lfs, q, o);
    std::printf("torus level 3, max ratio %.4f: eps %.4f certified %d (%ld sub-patches, %ld evaluations)\n", m, o.eps,
                int(pass.certified()), pass.subPatchesCertified, pass.evaluations);
    EXPECT_TRUE(pass.certified());
    EXPECT_EQ(pass.subPatchesExcluded, 0);

    o.eps = 0.8 * m;
    const EpsCertificate fail = certifyEpsSample(*run.surface, *run.lfs, q, o);
    EXPECT_FALSE(fail.certified());
    EXPECT_GT(fail.violations, 0);
    const PointIndex index(q);
    for (const EpsCertificateFailure& f : fail.failures) {
        if (!f.violation) continue;
        const double d = index.nearestDistance(f.p), l = run.lfs->lfs(f.p);
        EXPECT_GE(d, o.eps * l * (1 - 1e-12)) << "a reported violation is not one";
        EXPECT_NEAR(f.g, d - o.eps * l, 1e-12 * run.surface->diameter());
        // The point lies on the surface (it is an evaluation of the patch).
        EXPECT_LT(run.bvh->nearest(f.p, 0.1 * run.surface->diameter(), ClosestPointOptions{}).distance, 1e-6 * run.surface->diameter());
    }
}

// The tight eps-sampling proves each sub-patch covered by its own corners, so its samples
// are an eps-sample outside the delta-disks: the certificate, which knows nothing of how they
// were made, must find the same; and a point set with a hole (every sample of one patch's
// interior dropped) must fail there.
TEST(EpsCertificate, CertifiesTheTightSamplingAndFindsAHole) {
    const AxisRun& run = sharedAxis("eight400", kFootLevel);
    const double D = run.surface->diameter();
    EpsSamplingOptions so;
    so.eps = 1;
    so.singularRadius = 0.02 * D;
    const EpsSampling sampling = computeEpsSampling(*run.surface, *run.lfs, so);
    std::vector<Vec3> q;
    for (const EpsSample& s : sampling.samples) q.push_back(s.p);
    EpsCertificateOptions o;
    o.eps = 1;
    o.singularRadius = so.singularRadius;
    const EpsCertificate c = certifyEpsSample(*run.surface, *run.lfs, q, o);
    std::printf("eight400 tight sampling, %zu samples: certified %d, %ld sub-patches, %ld within delta, %ld "
                "violations, %ld undecided\n",
                q.size(), int(c.certified()), c.subPatchesCertified, c.subPatchesExcluded, c.violations, c.undecided);
    EXPECT_TRUE(c.certified());

    // The same call again, another thread schedule: the same result.
    const EpsCertificate again = certifyEpsSample(*run.surface, *run.lfs, q, o);
    EXPECT_EQ(again.subPatchesCertified, c.subPatchesCertified);
    EXPECT_EQ(again.evaluations, c.evaluations);

    // A hole: drop every sample nearer than rho to a patch's centre c, rho its distance to the
    // nearest corner, on the patch where rho / lfs(c) is largest. Then d(c, Q) >= rho > eps lfs(c):
    // a violation the certificate must report, in that patch.
    int k = -1;
    double best = 0, rho = 0;
    Vec3 centre = Vec3::Zero();
    for (int patch = 0; patch < run.surface->numPatches(); ++patch) {
        const Vec3 c = run.surface->position(patch, 1.0 / 3, 1.0 / 3);
        const double r = std::min({(c - run.surface->position(patch, 0, 0)).norm(), (c - run.surface->position(patch, 1, 0)).norm(),
                                   (c - run.surface->position(patch, 0, 1)).norm()});
        if (r / run.lfs->lfs(c) > best) best = r / run.lfs->lfs(c), k = patch, rho = r, centre = c;
    }
    ASSERT_GT(best, o.eps);
    std::vector<Vec3> holed;
    for (const Vec3& p : q)
        if ((p - centre).norm() >= rho) holed.push_back(p);
    ASSERT_LT(holed.size(), q.size());
    const EpsCertificate h = certifyEpsSample(*run.surface, *run.lfs, holed, o);
    EXPECT_FALSE(h.certified());
    EXPECT_GT(h.violations, 0);
    bool inHole = false;
    for (const EpsCertificateFailure& f : h.failures) inHole |= f.patch == k && f.violation;
    EXPECT_TRUE(inHole);
}

TEST(EpsCertificate, RejectsBadInput) {
    const AxisRun& run = sharedAxis("torus", kFootLevel);
    EpsCertificateOptions o;
    EXPECT_THROW(certifyEpsSample(*run.surface, *run.lfs, {}, o), InputError);
    o.eps = 0;
    EXPECT_THROW(certifyEpsSample(*run.surface, *run.lfs, {Vec3::Zero()}, o), InputError);
}
