#include "medialoop/medial/TorusStudy.h"
#include "medialoop/base/Errors.h"
#include "medialoop/surface/PatchBvh.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>

namespace medialoop {

double torusSignedDistance(const Vec3& p, double R, double r) {
    const double rho = std::hypot(p.x(), p.y());
    return std::hypot(rho - R, p.z()) - r;
}

double loopTorusOffset(double R, double r, int nu, int nv, double v) {
    const double hu = 2 * M_PI / nu, hv = 2 * M_PI / nv;
    return -(hu * hu * (R + r * std::cos(v)) * std::cos(v) + hv * hv * r) / 6;
}

TorusMedialSegment loopTorusMedialSegment(double R, double r, int nu, int /*nv*/) {
    const double hu = 2 * M_PI / nu;
    return {-hu * hu * R / 6, hu * hu * r / 3};
}

double distanceToSegment(const TorusMedialSegment& s, double R, double x, double z) {
    const double dz = std::max(0.0, std::abs(z) - s.halfLength);
    return std::hypot(x - (R + s.shift), dz);
}

std::vector<Vec3> raySection(const PatchBvh& bvh, const Vec3& centre, const Vec3& a, const Vec3& b, int n, double start,
                             double tolerance, const CancelToken* cancel) {
    if (n < 3) throw InputError("raySection: need at least 3 rays");
    const LimitSurface& surface = bvh.surface();
    const double D = surface.diameter();
    std::vector<Vec3> out(std::size_t(n), Vec3::Zero());
    std::atomic<int> failed{-1};
    ClosestPointOptions o;
    o.tauMesh = std::max(tolerance * 1e-2, 1e-14 * D);
    tbb::parallel_for(0, n, [&](int k) {
        if ((cancel && cancel->cancelled()) || failed.load() >= 0) return;
        const double angle = 2 * M_PI * k / n;
        const Vec3 d = std::cos(angle) * a + std::sin(angle) * b;
        double t = start;
        bool done = false;
        for (int it = 0; it < 60 && !done; ++it) {
            const Vec3 x = centre + t * d;
            const SurfaceHit hit = bvh.nearest(x, D, o);
            if (hit.patch < 0) break;
            const Vec3 normal = surface.evaluate(hit.patch, hit.u, hit.v).normal();
            const double along = d.dot(normal);
            if (std::abs(along) < 0.1) break;  // nearly tangent: the crossing is ill-defined
            const double step = (x - hit.p).dot(normal) / along;
            t -= step;
            done = std::abs(step) < tolerance;
        }
        if (!done) {
            int expected = -1;
            failed.compare_exchange_strong(expected, k);
            return;
        }
        out[std::size_t(k)] = centre + t * d;
    });
    if (cancel && cancel->cancelled()) throw Cancelled();
    if (failed.load() >= 0)
        throw InputError("raySection: ray " + std::to_string(failed.load()) + " does not cross the surface cleanly");
    return out;
}

std::vector<Vec3> soupSection(const MedialSoup& soup, const Plane& plane) {
    std::vector<Vec3> out;
    for (const SectionPolyline& l : sectionTriangles(soup.points, soup.triangles, plane).polylines)
        out.insert(out.end(), l.points.begin(), l.points.end());
    return out;
}

}  // namespace medialoop
