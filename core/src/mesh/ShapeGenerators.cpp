#include "medialoop/mesh/ShapeGenerators.h"
#include "medialoop/base/Errors.h"

#include <cmath>
#include <map>

namespace medialoop {

TriMesh makeTorus(double R, double r, int nu, int nv) {
    if (!(R > r && r > 0)) throw InputError("torus needs R > r > 0");
    if (nu < 3 || nv < 3) throw InputError("torus needs nu, nv >= 3");
    // Refused before the vectors are sized (100000 x 100000 ran out of memory).
    if (double(nu) * double(nv) > 1e7)
        throw InputError("torus of " + std::to_string(nu) + " x " + std::to_string(nv) + " = " +
                         std::to_string(long(double(nu) * double(nv))) + " vertices: at most 1e7");
    TriMesh m;
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            double u = 2 * M_PI * i / nu, v = 2 * M_PI * j / nv;
            m.points.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
                                  r * std::sin(v));
        }
    auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
    // Same diagonal in every quad: all valences are 6. (i, j) -> (i+1, j) -> (i+1, j+1) is
    // counter-clockwise seen from outside, since du x dv points outward for this parametrisation.
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
            m.faces.push_back({a, b, c});
            m.faces.push_back({a, c, d});
        }
    return m;
}

TriMesh makeCrossPrism(double halfWidth, double height) {
    if (!(halfWidth > 0 && height > 0) || !std::isfinite(halfWidth * height))
        throw InputError("cross prism sizes must be positive");
    const double a = halfWidth, b = 3 * halfWidth, h = height;
    const double poly[12][2] = {{a, -a}, {b, -a}, {b, a},   {a, a},   {a, b},   {-a, b},
                                {-a, a}, {-b, a}, {-b, -a}, {-a, -a}, {-a, -b}, {a, -b}};
    TriMesh m;
    for (double z : {-h / 2, h / 2})
        for (const auto& p : poly) m.points.emplace_back(p[0], p[1], z);
    m.points.emplace_back(0, 0, -h / 2);
    m.points.emplace_back(0, 0, h / 2);
    const int n = 12, bottom = 24, top = 25;
    for (int i = 0; i < n; ++i) {
        const int j = (i + 1) % n;
        m.faces.push_back({i, j, n + j});
        m.faces.push_back({i, n + j, n + i});
        m.faces.push_back({top, n + i, n + j});
        m.faces.push_back({bottom, j, i});
    }
    return m;
}

TriMesh makeCuboid(double sx, double sy, double sz) {
    if (!(sx > 0 && sy > 0 && sz > 0)) throw InputError("cuboid sizes must be positive");
    TriMesh m;
    for (int i = 0; i < 8; ++i)
        m.points.emplace_back((i & 1 ? 0.5 : -0.5) * sx, (i & 2 ? 0.5 : -0.5) * sy, (i & 4 ? 0.5 : -0.5) * sz);
    // Each face quad (a, b, c, d) counter-clockwise from outside; its diagonal joins the one of
    // vertex 0 or 7 it contains.
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
        int s = 0;
        while (q[s] != 0 && q[s] != 7) ++s;
        int a = q[s], b = q[(s + 1) % 4], c = q[(s + 2) % 4], d = q[(s + 3) % 4];
        m.faces.push_back({a, b, c});
        m.faces.push_back({a, c, d});
    }
    return m;
}

TriMesh makeIcosphere(int level) {
    if (level < 0 || level > 8) throw InputError("icosphere level must be in [0, 8]");
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    TriMesh m;
    const double raw[12][3] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                               {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    for (const auto& p : raw) m.points.push_back(Vec3(p[0], p[1], p[2]).normalized());
    m.faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
               {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
               {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    for (int l = 0; l < level; ++l) {
        std::map<std::pair<int, int>, int> mid;
        auto midpoint = [&](int a, int b) {
            auto key = std::minmax(a, b);
            auto it = mid.find(key);
            if (it != mid.end()) return it->second;
            m.points.push_back((m.points[a] + m.points[b]).normalized());
            return mid[key] = int(m.points.size()) - 1;
        };
        std::vector<Tri> next;
        for (const Tri& f : m.faces) {
            int ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
            next.push_back({f[0], ab, ca});
            next.push_back({f[1], bc, ab});
            next.push_back({f[2], ca, bc});
            next.push_back({ab, bc, ca});
        }
        m.faces.swap(next);
    }
    return m;
}

}  // namespace medialoop
