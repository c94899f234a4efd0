#include "medialoop/medial/ShrinkingCircle2d.h"
#include "medialoop/base/Errors.h"

#include <cmath>
#include <limits>

namespace medialoop {

std::vector<MedialCircle2d> shrinkingCircles2d(const std::vector<Vec2>& polygon, double tau) {
    const std::size_t n = polygon.size();
    if (n < 3) throw InputError("shrinkingCircles2d: need at least 3 vertices");
    double area2 = 0, extent = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 &p = polygon[i], &q = polygon[(i + 1) % n];
        area2 += p.x() * q.y() - q.x() * p.y();
        extent = std::max(extent, (p - polygon[0]).norm());
    }
    if (area2 == 0) throw InputError("shrinkingCircles2d: the polygon has no area");
    const double orient = area2 > 0 ? 1.0 : -1.0;  // counter-clockwise: the inside is to the left
    std::vector<MedialCircle2d> out(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 p = polygon[i];
        const Vec2 e0 = (p - polygon[(i + n - 1) % n]).normalized(), e1 = (polygon[(i + 1) % n] - p).normalized();
        Vec2 t = e0 + e1;
        Vec2 normal = orient * Vec2(-t.y(), t.x());  // left of the tangent
        if (normal.norm() == 0) normal = orient * Vec2(-e1.y(), e1.x());
        normal.normalize();
        double r = 2 * extent;
        MedialCircle2d c;
        for (int it = 0; it < 200; ++it) {
            const Vec2 centre = p + r * normal;
            double best = std::numeric_limits<double>::infinity();
            std::size_t nearest = i;
            for (std::size_t j = 0; j < n; ++j) {
                if (j == i) continue;
                const double d = (polygon[j] - centre).squaredNorm();
                if (d < best) best = d, nearest = j;
            }
            ++c.iterations;
            if (std::sqrt(best) >= r - tau) break;
            const Vec2 w = polygon[nearest] - p;
            const double denom = 2 * normal.dot(w);
            if (denom <= 0) break;  // cannot happen for a point inside the tangent circle
            const double next = w.squaredNorm() / denom;
            if (r - next < tau) {
                r = next;
                break;
            }
            r = next;
        }
        c.radius = r;
        c.centre = p + r * normal;
        out[i] = c;
    }
    return out;
}

}  // namespace medialoop
