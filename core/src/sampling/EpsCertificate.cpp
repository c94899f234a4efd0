#include "medialoop/sampling/EpsCertificate.h"
#include "medialoop/base/Errors.h"
#include "medialoop/base/Geometry.h"
#include "medialoop/base/Parameters.h"
#include "medialoop/sampling/EnclosingSphere.h"
#include "medialoop/sampling/EpsSampling.h"
#include "base/CgalKernel.h"

#include <boost/iterator/counting_iterator.hpp>
#include <tbb/parallel_for.h>

#include <array>
#include <cmath>
#include <limits>

namespace medialoop {
namespace {

struct PatchCertificate {
    long certified = 0, excluded = 0, violations = 0, undecided = 0, evaluations = 0;
    std::vector<EpsCertificateFailure> failures;
};

struct SubPatch {
    std::array<Vec2, 3> uv;
    int depth;
};

}  // namespace

EpsCertificate certifyEpsSample(const LimitSurface& s, const LfsOracle& lfs, const std::vector<Vec3>& points,
                                const EpsCertificateOptions& o, const ProgressCallback& progress,
                                const CancelToken* cancel) {
    checkEps(o.eps);
    if (points.empty()) throw InputError("eps certificate: no sample points");
    const double D = s.diameter(), tau = tauMesh(D, o.tolExp);
    EpsSamplingOptions so;
    so.tolExp = o.tolExp;
    so.singularRadius = o.singularRadius;
    const double delta = singularRadius(so, D);

    std::vector<cgal::Point> Q;
    Q.reserve(points.size());
    for (const Vec3& p : points) Q.push_back(cgal::toPoint(p));
    cgal::IndexedTree tree(boost::counting_iterator<std::size_t>(0), boost::counting_iterator<std::size_t>(Q.size()),
                           cgal::IndexedTree::Splitter(), cgal::IndexedTraits(cgal::IndexedPointMap{&Q}));
    tree.build();  // now, so that the parallel queries only read
    auto distanceToQ = [&](const Vec3& p) {
        cgal::IndexedSearch nn(tree, cgal::toPoint(p), 1, 0, true, cgal::IndexedDistance(cgal::IndexedPointMap{&Q}));
        return std::sqrt(nn.begin()->second);
    };
    // Positions of a sub-patch are evaluated here, those of Q elsewhere: a hair of slack.
    CertifiedMaxOptions cover = o.cover;
    cover.pad = std::max(cover.pad, 1e-9 * D);
    const double lipschitz = 1 + o.eps;

    const int K = s.numPatches();
    std::vector<PatchCertificate> per(K);
    StageProgress stage("eps certificate", K, progress, cancel);
    tbb::parallel_for(0, K, [&](int k) {
        PatchCertificate& pc = per[k];
        const std::vector<Vec3> singular = singularCornerPoints(s, k);
        std::vector<SubPatch> work{{{Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)}, 0}};  // LIFO: a fixed order
        long steps = 0;
        while (!work.empty()) {
            if (cancel && (++steps & 63) == 0 && cancel->cancelled()) throw Cancelled();
            const SubPatch t = work.back();
            work.pop_back();
            if (!singular.empty()) {
                const EnclosingSphere ball = enclosingSphere(s, k, t.uv[0], t.uv[1], t.uv[2], 4, tau);
                bool inside = false;
                for (const Vec3& e : singular) inside |= (ball.centre - e).norm() + ball.radius <= delta;
                if (inside) {
                    ++pc.excluded;
                    continue;
                }
            }
            EpsCertificateFailure worst{k, Vec3::Zero(), -std::numeric_limits<double>::infinity(), 0, false};
            auto G = [&](const Vec3& p) {
                const double l = lfs.lfs(p), g = distanceToQ(p) - o.eps * l;
                if (g > worst.g) worst.p = p, worst.g = g, worst.lfs = l;
                return g;
            };
            const CertifiedMax m = certifiedMaximum(s, k, t.uv[0], t.uv[1], t.uv[2], G, lipschitz, 0.0, cover);
            pc.evaluations += m.evaluations;
            if (m.upper < 0) {
                ++pc.certified;
                continue;
            }
            // G >= 0 at a sample (a violation unless that sample lies in a delta-disk, which
            // only a finer split can tell apart), or a cell undecided after its splits.
            bool violation = m.lower >= 0;
            for (const Vec3& e : singular) violation &= (worst.p - e).norm() > delta;
            if (violation || t.depth >= o.maxDepth) {
                worst.violation = violation;
                ++(violation ? pc.violations : pc.undecided);
                pc.failures.push_back(worst);
                continue;
            }
            const Vec2 ab = (t.uv[0] + t.uv[1]) / 2, bc = (t.uv[1] + t.uv[2]) / 2, ca = (t.uv[2] + t.uv[0]) / 2;
            const int d = t.depth + 1;
            work.push_back({{ab, bc, ca}, d});
            work.push_back({{ca, bc, t.uv[2]}, d});
            work.push_back({{ab, t.uv[1], bc}, d});
            work.push_back({{t.uv[0], ab, ca}, d});
        }
        stage.step();
    });
    stage.finish();

    EpsCertificate out;
    out.eps = o.eps;
    out.singularRadius = delta;
    for (const PatchCertificate& pc : per) {
        out.subPatchesCertified += pc.certified;
        out.subPatchesExcluded += pc.excluded;
        out.violations += pc.violations;
        out.undecided += pc.undecided;
        out.evaluations += pc.evaluations;
        out.failures.insert(out.failures.end(), pc.failures.begin(), pc.failures.end());
    }
    return out;
}

}  // namespace medialoop
