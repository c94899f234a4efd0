#include "medialoop/medial/EvStudy.h"
#include "medialoop/base/Errors.h"
#include "medialoop/base/Parameters.h"
#include "medialoop/surface/PatchBvh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace medialoop {

std::vector<ExtraordinaryVertex> selectStudyVertices(const TriMesh& mesh, int maxEvs) {
    std::vector<ExtraordinaryVertex> all = extraordinaryVertices(mesh);
    if (maxEvs <= 0 || int(all.size()) <= maxEvs) return all;
    std::set<int> picked;  // indices into ALL
    std::set<int> valences;
    for (int i = 0; i < int(all.size()); ++i)
        if (valences.insert(all[i].eigen.valence).second) picked.insert(i);
    // Evenly strided over the rest until MAX_EVS (or every valence, if there are more).
    std::vector<int> rest;
    for (int i = 0; i < int(all.size()); ++i)
        if (!picked.count(i)) rest.push_back(i);
    const int want = maxEvs - int(picked.size());
    for (int j = 0; j < want && !rest.empty(); ++j)
        picked.insert(rest[std::size_t((double(j) + 0.5) * double(rest.size()) / double(want))]);
    std::vector<ExtraordinaryVertex> out;
    for (int i : picked) out.push_back(all[i]);
    return out;
}

std::vector<EvRay> evRays(const TriMesh& control, const std::vector<ExtraordinaryVertex>& evs) {
    std::vector<int> firstFace(control.points.size(), -1);
    for (int f = int(control.faces.size()) - 1; f >= 0; --f)
        for (int c = 0; c < 3; ++c) firstFace[control.faces[f][c]] = f;
    const Vec2 corners[3] = {Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)};
    std::vector<EvRay> rays;
    for (const auto& ev : evs) {
        EvRay r;
        r.vertex = ev.vertex;
        r.eigen = ev.eigen;
        r.patch = firstFace[ev.vertex];
        if (r.patch < 0) throw InputError("vertex " + std::to_string(ev.vertex) + " is in no face");
        const Tri& f = control.faces[r.patch];
        r.corner = f[0] == ev.vertex ? 0 : f[1] == ev.vertex ? 1 : 2;
        r.origin = corners[r.corner];
        const Vec2 a = corners[(r.corner + 1) % 3] - r.origin, b = corners[(r.corner + 2) % 3] - r.origin;
        r.direction = (a.normalized() + b.normalized()).normalized();
        rays.push_back(r);
    }
    return rays;
}

std::vector<double> studyRhos(const EvStudyOptions& o) {
    std::vector<double> rhos;
    for (int k = 1; k <= o.finestExp; ++k) rhos.push_back(std::ldexp(1.0, -k));
    return rhos;
}

std::vector<EvCurve> studyRays(const LimitSurface& surface, const PatchBvh& bvh, const LfsOracle* lfs,
                               const std::vector<EvRay>& rays, const EvStudyOptions& options,
                               const CancelToken* cancel) {
    const std::vector<double> rhos = studyRhos(options);
    // The foot "tessellation": just the ray samples (the sphere search reads only vertices).
    Tessellation foot;
    foot.level = 0;
    for (const EvRay& r : rays)
        for (double rho : rhos) {
            const Vec2 uv = r.at(rho);
            SurfaceSample s;
            s.patch = r.patch;
            s.u = uv.x();
            s.v = uv.y();
            s.geom = surface.evaluate(r.patch, s.u, s.v);
            foot.vertices.push_back(s);
        }
    const MedialSpheres spheres = computeMedialSpheres(surface, bvh, foot, options.spheres, {}, cancel);
    std::vector<double> lfsAt(foot.vertices.size(), std::numeric_limits<double>::quiet_NaN());
    if (lfs) {
        std::vector<Vec3> q;
        q.reserve(foot.vertices.size());
        for (const auto& s : foot.vertices) q.push_back(s.geom.p);
        lfsAt = lfs->lfs(q);
    }
    const double D = surface.diameter();
    auto radius = [&](const MedialSphere& m) {
        return m.status == SphereStatus::Unbounded ? std::numeric_limits<double>::infinity() : m.radius / D;
    };
    std::vector<EvCurve> out;
    std::size_t i = 0;
    for (const EvRay& r : rays) {
        EvCurve c;
        c.vertex = r.vertex;
        c.eigen = r.eigen;
        c.rho = rhos;
        for (std::size_t k = 0; k < rhos.size(); ++k, ++i) {
            c.inner.push_back(radius(spheres.inner[i]));
            c.outer.push_back(radius(spheres.outer[i]));
            c.innerStatus.push_back(spheres.inner[i].status);
            c.outerStatus.push_back(spheres.outer[i].status);
            c.lfs.push_back(lfsAt[i] / D);
        }
        out.push_back(std::move(c));
    }
    return out;
}

LogLogFit fitLogLog(const std::vector<double>& rho, const std::vector<double>& radius, double rhoLo, double rhoHi) {
    LogLogFit fit;
    fit.exponent = std::numeric_limits<double>::quiet_NaN();
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int n = 0;
    fit.rhoMin = std::numeric_limits<double>::infinity();
    fit.rhoMax = 0;
    for (std::size_t i = 0; i < rho.size() && i < radius.size(); ++i) {
        if (!(rho[i] >= rhoLo * (1 - 1e-12) && rho[i] <= rhoHi * (1 + 1e-12))) continue;
        if (!std::isfinite(radius[i]) || !(radius[i] > 0)) continue;
        const double x = std::log2(rho[i]), y = std::log2(radius[i]);
        sx += x, sy += y, sxx += x * x, sxy += x * y, ++n;
        fit.rhoMin = std::min(fit.rhoMin, rho[i]);
        fit.rhoMax = std::max(fit.rhoMax, rho[i]);
    }
    fit.points = n;
    if (n < 3) return fit;
    const double den = n * sxx - sx * sx;
    if (den > 0) fit.exponent = (n * sxy - sx * sy) / den;
    return fit;
}

double theoryExponent(const LoopEigenstructure& e, int approxLevel, double /*rhoLo*/, double rhoHi) {
    if (e.boundedCurvature) return 0;
    // Bfr: the Gregory cap covers rho < 2^-a; a range inside it sees bounded curvature.
    if (approxLevel > 0 && rhoHi <= std::ldexp(1.0, -approxLevel) * (1 + 1e-12)) return 0;
    return std::log2(e.nu / (e.lambda1 * e.lambda1));
}

std::string EvEvaluator::name() const {
    return evaluator == LimitSurface::Evaluator::Exact ? "exact" : "bfr:" + std::to_string(approxLevel);
}

EvEvaluator parseEvEvaluator(const std::string& text) {
    EvEvaluator e;
    if (text == "exact") return e;
    if (text.rfind("bfr:", 0) == 0) {
        const std::string num = text.substr(4);
        std::size_t used = 0;
        int a = 0;
        try {
            a = std::stoi(num, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (num.empty() || used != num.size())
            throw InputError("evaluator '" + text + "': expected bfr:A with an integer A");
        if (!kApproxLevel.contains(a))
            throw InputError("evaluator '" + text + "': " + kApproxLevel.what + " must be in [" +
                             std::to_string(kApproxLevel.lo) + ", " + std::to_string(kApproxLevel.hi) + "], got " +
                             std::to_string(a));
        e.evaluator = LimitSurface::Evaluator::Bfr;
        e.approxLevel = a;
        return e;
    }
    throw InputError("unknown evaluator '" + text + "' (expected exact or bfr:A, A in [" +
                     std::to_string(kApproxLevel.lo) + ", " + std::to_string(kApproxLevel.hi) + "])");
}

}  // namespace medialoop
