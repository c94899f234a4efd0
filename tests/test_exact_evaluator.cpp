// The exact (Gregory-free) Loop evaluator, LimitSurface::Options::evaluator = Exact, against
// references that do not use it: Loop refinement and the limit-point mask written here,
// OpenSubdiv's Bfr on regular patches, finite differences, continuity across patch edges,
// the convex hull of the patch points, and the limit tangent masks at extraordinary corners.
#include "medialoop/mesh/MeshValidation.h"
#include "medialoop/mesh/ShapeGenerators.h"
#include "medialoop/surface/LimitSurface.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <queue>
#include <random>
#include <set>
#include <string>

using namespace medialoop;

namespace {

// ---------------------------------------------------------------------------------------
// Independent reference: Loop's rules on a piece of mesh, refined only where the rules have
// all their input, and the limit-point mask.

double refBeta(int n) {
    const double c = 3.0 / 8.0 + 0.25 * std::cos(2.0 * M_PI / n);
    return (5.0 / 8.0 - c * c) / n;
}

Vec3 refLimitPoint(const Vec3& centre, const std::vector<Vec3>& ring) {
    const int n = int(ring.size());
    const double w = 1.0 / (n + 3.0 / (8.0 * refBeta(n)));
    Vec3 sum = Vec3::Zero();
    for (const Vec3& p : ring) sum += p;
    return (1.0 - n * w) * centre + w * sum;
}

Vec2 cornerUV(int i) { return i == 0 ? Vec2(0, 0) : (i == 1 ? Vec2(1, 0) : Vec2(0, 1)); }

// A piece of a refined control mesh; every face knows its coarse face and corner (u, v).
struct Piece {
    std::vector<Vec3> points;
    std::vector<Tri> faces;
    std::vector<int> coarseFace;
    std::vector<std::array<Vec2, 3>> uv;
    int tracked = -1;  // the vertex whose neighbourhood is kept

    static Piece whole(const TriMesh& m, int tracked) {
        Piece p;
        p.points = m.points;
        p.faces = m.faces;
        for (std::size_t f = 0; f < m.faces.size(); ++f) {
            p.coarseFace.push_back(int(f));
            p.uv.push_back({cornerUV(0), cornerUV(1), cornerUV(2)});
        }
        p.tracked = tracked;
        return p;
    }

    // Opposite vertices of every undirected edge.
    std::map<std::pair<int, int>, std::vector<int>> opposites() const {
        std::map<std::pair<int, int>, std::vector<int>> opp;
        for (const Tri& f : faces)
            for (int i = 0; i < 3; ++i) opp[std::minmax(f[i], f[(i + 1) % 3])].push_back(f[(i + 2) % 3]);
        return opp;
    }

    // Neighbours of every vertex whose fan is closed here (every edge at it has two faces).
    std::map<int, std::set<int>> interiorRings() const {
        std::map<int, std::set<int>> ring;
        std::set<int> open;
        for (const auto& [e, opp] : opposites()) {
            ring[e.first].insert(e.second);
            ring[e.second].insert(e.first);
            if (opp.size() != 2) open.insert({e.first, e.second});
        }
        for (int v : open) ring.erase(v);
        return ring;
    }

    Piece refined() const {
        Piece out;
        const auto rings = interiorRings();
        out.points.assign(points.size(), Vec3::Constant(std::nan("")));
        std::vector<bool> ok(points.size(), false);
        for (const auto& [v, ring] : rings) {
            const int n = int(ring.size());
            Vec3 sum = Vec3::Zero();
            for (int j : ring) sum += points[j];
            out.points[v] = (1.0 - n * refBeta(n)) * points[v] + refBeta(n) * sum;
            ok[v] = true;
        }
        std::map<std::pair<int, int>, int> edgePoint;
        for (const auto& [e, opp] : opposites()) {
            if (opp.size() != 2) continue;
            edgePoint[e] = int(out.points.size());
            out.points.push_back(3.0 / 8.0 * (points[e.first] + points[e.second]) + 1.0 / 8.0 * (points[opp[0]] + points[opp[1]]));
            ok.push_back(true);
        }
        auto mid = [&](int a, int b) {
            auto it = edgePoint.find(std::minmax(a, b));
            return it == edgePoint.end() ? -1 : it->second;
        };
        for (std::size_t f = 0; f < faces.size(); ++f) {
            const int a = faces[f][0], b = faces[f][1], c = faces[f][2];
            const int ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
            const auto& q = uv[f];
            const Vec2 qab = 0.5 * (q[0] + q[1]), qbc = 0.5 * (q[1] + q[2]), qca = 0.5 * (q[2] + q[0]);
            const Tri children[4] = {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}};
            const std::array<Vec2, 3> childUV[4] = {{q[0], qab, qca}, {q[1], qbc, qab}, {q[2], qca, qbc}, {qab, qbc, qca}};
            for (int k = 0; k < 4; ++k) {
                const Tri& ch = children[k];
                if (!std::all_of(ch.begin(), ch.end(), [&](int i) { return i >= 0 && ok[i]; })) continue;
                out.faces.push_back(ch);
                out.coarseFace.push_back(coarseFace[f]);
                out.uv.push_back(childUV[k]);
            }
        }
        out.tracked = tracked;
        return out;
    }

    // Graph distance of every vertex from the tracked one.
    std::map<int, int> distances() const {
        std::map<int, std::set<int>> adj;
        for (const Tri& f : faces)
            for (int i = 0; i < 3; ++i) {
                adj[f[i]].insert(f[(i + 1) % 3]);
                adj[f[i]].insert(f[(i + 2) % 3]);
            }
        std::map<int, int> dist{{tracked, 0}};
        std::queue<int> todo;
        todo.push(tracked);
        while (!todo.empty()) {
            const int v = todo.front();
            todo.pop();
            for (int w : adj[v])
                if (!dist.count(w)) {
                    dist[w] = dist[v] + 1;
                    todo.push(w);
                }
        }
        return dist;
    }

    // Keeps the faces within RADIUS edges of the tracked vertex: refinement stays local.
    Piece pruned(int radius) const {
        const auto dist = distances();
        auto near = [&](int v) {
            auto it = dist.find(v);
            return it != dist.end() && it->second <= radius;
        };
        Piece out;
        std::map<int, int> index;
        auto id = [&](int v) {
            auto [it, inserted] = index.emplace(v, int(out.points.size()));
            if (inserted) out.points.push_back(points[v]);
            return it->second;
        };
        for (std::size_t f = 0; f < faces.size(); ++f) {
            const Tri& t = faces[f];
            if (!near(t[0]) || !near(t[1]) || !near(t[2])) continue;
            out.faces.push_back({id(t[0]), id(t[1]), id(t[2])});
            out.coarseFace.push_back(coarseFace[f]);
            out.uv.push_back(uv[f]);
        }
        out.tracked = index.at(tracked);
        return out;
    }
};

// Closed bipyramid: N equator vertices (valence 4) and two apexes of valence N (index N on
// top). A deterministic jitter breaks every symmetry, so all Fourier modes of the apex
// rings, j = 2 included, are present.
TriMesh makeBipyramid(int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> jitter(-0.1, 0.1);
    TriMesh m;
    for (int i = 0; i < n; ++i) {
        const double a = 2 * M_PI * i / n;
        m.points.emplace_back(std::cos(a) + jitter(rng), std::sin(a) + jitter(rng), jitter(rng));
    }
    m.points.emplace_back(jitter(rng), jitter(rng), 1.0 + jitter(rng));
    m.points.emplace_back(jitter(rng), jitter(rng), -1.0 + jitter(rng));
    for (int i = 0; i < n; ++i) {
        const int j = (i + 1) % n;
        m.faces.push_back({i, j, n});
        m.faces.push_back({j, i, n + 1});
    }
    return m;
}

LimitSurface::Options options(LimitSurface::Evaluator evaluator) {
    LimitSurface::Options o;
    o.evaluator = evaluator;
    o.approxLevelSmooth = 8;
    return o;
}

// The outward planes (n, n.a) of the convex hull of POINTS (CGAL), oriented away from their centroid.
std::vector<std::pair<Vec3, double>> hullPlanes(const std::vector<Vec3>& points, double D) {
    using K = CGAL::Exact_predicates_inexact_constructions_kernel;
    std::vector<K::Point_3> cp;
    for (const Vec3& p : points) cp.emplace_back(p.x(), p.y(), p.z());
    CGAL::Surface_mesh<K::Point_3> hull;
    CGAL::convex_hull_3(cp.begin(), cp.end(), hull);
    Vec3 centroid = Vec3::Zero();
    for (const Vec3& p : points) centroid += p;
    centroid /= double(points.size());
    std::vector<std::pair<Vec3, double>> planes;
    for (auto f : hull.faces()) {
        std::vector<Vec3> v;
        for (auto x : CGAL::vertices_around_face(hull.halfedge(f), hull)) {
            const auto& p = hull.point(x);
            v.emplace_back(p.x(), p.y(), p.z());
        }
        Vec3 n = (v[1] - v[0]).cross(v[2] - v[0]);
        if (n.norm() < 1e-14 * D * D) continue;
        n.normalize();
        if (n.dot(centroid - v[0]) > 0) n = -n;
        planes.emplace_back(n, n.dot(v[0]));
    }
    return planes;
}
constexpr auto kExact = LimitSurface::Evaluator::Exact;
constexpr auto kBfr = LimitSurface::Evaluator::Bfr;

TriMesh hand480() { return loadControlMesh(std::string(MEDIALOOP_ASSETS_DIR) + "/hand480.off").mesh; }

// Barycentric distance from (u, v) to the nearest extraordinary corner of PATCH.
double extraordinaryDistance(const PatchInfo& patch, double u, double v) {
    const double bary[3] = {1 - u - v, u, v};
    double d = 1e300;
    for (int c = 0; c < 3; ++c)
        if (patch.cornerExtraordinary[c]) d = std::min(d, 1 - bary[c]);
    return d;
}

std::vector<Vec2> randomUV(std::mt19937& rng, int count, double margin = 0.0) {
    std::uniform_real_distribution<double> U(0, 1);
    std::vector<Vec2> out;
    while (int(out.size()) < count) {
        const double u = U(rng), v = U(rng);
        if (u >= margin && v >= margin && 1 - u - v >= margin) out.emplace_back(u, v);
    }
    return out;
}

double maxNorm(std::initializer_list<Vec3> vs) {
    double m = 0;
    for (const Vec3& v : vs) m = std::max(m, v.norm());
    return m;
}

// ---------------------------------------------------------------------------------------

// Refined vertices near the apex of valence N, down to parameter distance 2^-12 from it:
// their limit points (the mask on the locally refined mesh) lie on the exact surface at
// their known (patch, u, v), from every patch that contains them.
TEST(ExactEvaluator, PositionsMatchRefinementNearExtraordinaryVertices) {
    const int levels = 12;
    for (int n = 3; n <= 12; ++n) {
        const TriMesh mesh = makeBipyramid(n, 300 + n);
        LimitSurface surface(mesh, options(kExact));
        const double D = surface.diameter();
        Piece piece = Piece::whole(mesh, n);
        double worst = 0, worstDeep = 0;
        int compared = 0;
        for (int level = 0; level <= levels; ++level) {
            if (level > 0) piece = piece.refined().pruned(4);
            const auto rings = piece.interiorRings();
            const auto dist = piece.distances();
            std::set<int> checked;
            for (std::size_t f = 0; f < piece.faces.size(); ++f)
                for (int i = 0; i < 3; ++i) {
                    const int v = piece.faces[f][i];
                    auto r = rings.find(v);
                    if (r == rings.end() || dist.at(v) > 2) continue;
                    std::vector<Vec3> ring;
                    for (int j : r->second) ring.push_back(piece.points[j]);
                    const Vec3 ref = refLimitPoint(piece.points[v], ring);
                    const Vec2 uv = piece.uv[f][i];
                    const double err = (surface.position(piece.coarseFace[f], uv.x(), uv.y()) - ref).norm();
                    EXPECT_LE(err, 1e-12 * D) << "valence " << n << " level " << level << " patch " << piece.coarseFace[f]
                                              << " uv " << uv.transpose();
                    worst = std::max(worst, err / D);
                    if (level == levels) worstDeep = std::max(worstDeep, err / D);
                    ++compared;
                    checked.insert(v);
                }
            EXPECT_GE(checked.size(), std::size_t(n + 1)) << "level " << level;
        }
        std::printf("[ exact positions ] valence %2d: max %.2e D over %d comparisons (level %d: %.2e D)\n", n, worst,
                    compared, levels, worstDeep);
    }
}

// Regular patches are the quartic box spline in both evaluators.
TEST(ExactEvaluator, RegularPatchesEqualBfr) {
    std::mt19937 rng(11);
    for (const auto& [name, mesh] : std::vector<std::pair<std::string, TriMesh>>{
             {"torus", makeTorus(3, 1, 12, 8)}, {"hand480", hand480()}, {"bipyramid7", makeBipyramid(7, 5)}}) {
        LimitSurface exact(mesh, options(kExact)), bfr(mesh, options(kBfr));
        const double D = exact.diameter();
        double worstP = 0, worstD1 = 0, worstD2 = 0;
        int regular = 0;
        for (int f = 0; f < exact.numPatches(); ++f) {
            EXPECT_EQ(exact.patch(f).regular, bfr.patch(f).regular) << name << " patch " << f;
            // The union of the corners' 1-rings; Bfr's irregular patches list a vertex or so more.
            const std::vector<int>&ce = exact.patch(f).controlVertices, &cb = bfr.patch(f).controlVertices;
            const std::set<int> se(ce.begin(), ce.end()), sb(cb.begin(), cb.end());
            EXPECT_TRUE(std::includes(sb.begin(), sb.end(), se.begin(), se.end())) << name << " patch " << f;
            if (!exact.patch(f).regular) continue;
            EXPECT_EQ(se, sb) << name << " patch " << f;  // the same 12, in each one's own order
            ++regular;
            std::vector<Vec2> uvs = randomUV(rng, 10);
            uvs.insert(uvs.end(), {Vec2(0, 0), Vec2(1, 0), Vec2(0, 1), Vec2(0.5, 0), Vec2(0.5, 0.5), Vec2(0, 0.25)});
            for (const Vec2& uv : uvs) {
                const SurfacePoint a = exact.evaluate(f, uv.x(), uv.y()), b = bfr.evaluate(f, uv.x(), uv.y());
                const double eP = (a.p - b.p).norm(), e1 = maxNorm({a.du - b.du, a.dv - b.dv}),
                             e2 = maxNorm({a.duu - b.duu, a.duv - b.duv, a.dvv - b.dvv});
                EXPECT_LE(eP, 1e-12 * D) << name << " patch " << f;
                EXPECT_LE(e1, 1e-12 * D) << name << " patch " << f;
                EXPECT_LE(e2, 1e-12 * D) << name << " patch " << f;
                EXPECT_LE((exact.position(f, uv.x(), uv.y()) - a.p).norm(), 1e-14 * D);
                worstP = std::max(worstP, eP / D);
                worstD1 = std::max(worstD1, e1 / D);
                worstD2 = std::max(worstD2, e2 / D);
            }
        }
        std::printf("[ regular vs Bfr ] %-10s %d regular patches: position %.1e D, first %.1e D, second %.1e D\n",
                    name.c_str(), regular, worstP, worstD1, worstD2);
    }
}

// Outside its end caps (farther than 2^-level from an extraordinary corner) Bfr evaluates
// exact box-spline sub-patches too: both evaluators agree on irregular patches there.
TEST(ExactEvaluator, IrregularPatchesEqualBfrOutsideEndCaps) {
    std::mt19937 rng(12);
    const int level = 6;
    for (const auto& [name, mesh] : std::vector<std::pair<std::string, TriMesh>>{
             {"bipyramid3", makeBipyramid(3, 1)}, {"bipyramid9", makeBipyramid(9, 2)}, {"cuboid", makeCuboid(2, 1, 1)},
             {"hand480", hand480()}}) {
        LimitSurface::Options bo = options(kBfr);
        bo.approxLevelSmooth = level;
        LimitSurface exact(mesh, options(kExact)), bfr(mesh, bo);
        const double D = exact.diameter();
        double worstP = 0, worstD = 0;
        for (int f = 0; f < exact.numPatches(); ++f) {
            if (exact.patch(f).regular) continue;
            for (const Vec2& uv : randomUV(rng, 20)) {
                if (extraordinaryDistance(exact.patch(f), uv.x(), uv.y()) < 2 * std::ldexp(1.0, -level)) continue;
                const SurfacePoint a = exact.evaluate(f, uv.x(), uv.y()), b = bfr.evaluate(f, uv.x(), uv.y());
                const double eP = (a.p - b.p).norm();
                const double eD = maxNorm({a.du - b.du, a.dv - b.dv, a.duu - b.duu, a.duv - b.duv, a.dvv - b.dvv});
                EXPECT_LE(eP, 1e-11 * D) << name << " patch " << f << " uv " << uv.transpose();
                EXPECT_LE(eD, 1e-9 * D) << name << " patch " << f << " uv " << uv.transpose();
                worstP = std::max(worstP, eP / D);
                worstD = std::max(worstD, eD / D);
            }
        }
        std::printf("[ irregular vs Bfr outside end caps ] %-10s position %.1e D, derivatives %.1e D\n", name.c_str(),
                    worstP, worstD);
    }
}

// Central differences of positions. First derivatives, step h1 = 1e-6: truncation
// h1^2 |p'''| ~ 1e-12 and round-off eps |p| / h1 ~ 1e-10, relative; bound 1e-6. Second
// derivatives, step h2 = 1e-4: round-off eps |p| / h2^2 ~ 1e-8; the surface is only C2
// across sub-patch edges, so a stencil that straddles one errs by O(h2 |p'''| / |p''|),
// which grows like 2^level of the sub-patch: ~1e-3 at the samples' 1/16 distance from an
// extraordinary vertex; bound 2e-3. Both relative to the derivative's size, with a floor at
// the first-derivative scale so that a vanishing second derivative asks for no absolute zero.
TEST(ExactEvaluator, DerivativesMatchFiniteDifferences) {
    std::mt19937 rng(13);
    const double h1 = 1e-6, h2 = 1e-4;
    for (const auto& [name, mesh] : std::vector<std::pair<std::string, TriMesh>>{{"bipyramid3", makeBipyramid(3, 3)},
                                                                                 {"bipyramid5", makeBipyramid(5, 4)},
                                                                                 {"bipyramid8", makeBipyramid(8, 6)},
                                                                                 {"bipyramid12", makeBipyramid(12, 7)},
                                                                                 {"cuboid", makeCuboid(2, 1, 1)},
                                                                                 {"hand480", hand480()}}) {
        LimitSurface surface(mesh, options(kExact));
        double worst1 = 0, worst2 = 0;
        int samples = 0;
        const int stride = std::max(1, surface.numPatches() / 48);
        for (int f = 0; f < surface.numPatches(); f += stride)
            for (const Vec2& uv : randomUV(rng, 30, 2 * h2)) {
                const double u = uv.x(), v = uv.y();
                if (extraordinaryDistance(surface.patch(f), u, v) < 1.0 / 16) continue;
                auto P = [&](double du, double dv) { return surface.position(f, u + du, v + dv); };
                const SurfacePoint s = surface.evaluate(f, u, v);
                const Vec3 du = (P(h1, 0) - P(-h1, 0)) / (2 * h1), dv = (P(0, h1) - P(0, -h1)) / (2 * h1);
                const Vec3 duu = (P(h2, 0) - 2 * s.p + P(-h2, 0)) / (h2 * h2);
                const Vec3 dvv = (P(0, h2) - 2 * s.p + P(0, -h2)) / (h2 * h2);
                const Vec3 duv = (P(h2, h2) - P(h2, -h2) - P(-h2, h2) + P(-h2, -h2)) / (4 * h2 * h2);
                const double scale1 = std::max(s.du.norm(), s.dv.norm());
                auto rel = [&](const Vec3& fd, const Vec3& exact) {
                    return (fd - exact).norm() / std::max(exact.norm(), scale1);
                };
                const double e1 = std::max(rel(du, s.du), rel(dv, s.dv));
                const double e2 = std::max({rel(duu, s.duu), rel(duv, s.duv), rel(dvv, s.dvv)});
                EXPECT_LE(e1, 1e-6) << name << " patch " << f << " uv " << u << "," << v;
                EXPECT_LE(e2, 2e-3) << name << " patch " << f << " uv " << u << "," << v;
                worst1 = std::max(worst1, e1);
                worst2 = std::max(worst2, e2);
                ++samples;
            }
        std::printf("[ exact derivatives ] %-11s %4d samples: first %.1e, second %.1e (relative)\n", name.c_str(), samples,
                    worst1, worst2);
    }
}

// A point of a shared control edge from both adjacent patches: same position and normal,
// also within 2^-20 of an extraordinary end of the edge and at the end itself. Edge j runs
// from corner j to corner j + 1; the neighbour traverses it the other way.
TEST(ExactEvaluator, SharedEdgesAgreeFromBothPatches) {
    auto edgeUV = [](int j, double t) { return Vec2((1.0 - t) * cornerUV(j) + t * cornerUV((j + 1) % 3)); };
    for (const auto& [name, mesh] : std::vector<std::pair<std::string, TriMesh>>{{"bipyramid3", makeBipyramid(3, 8)},
                                                                                 {"bipyramid4", makeBipyramid(4, 9)},
                                                                                 {"bipyramid8", makeBipyramid(8, 10)},
                                                                                 {"bipyramid11", makeBipyramid(11, 11)},
                                                                                 {"cuboid", makeCuboid(2, 1, 1)},
                                                                                 {"hand480", hand480()}}) {
        LimitSurface surface(mesh, options(kExact));
        const double D = surface.diameter();
        std::map<std::pair<int, int>, std::pair<int, int>> halfedge;
        for (int f = 0; f < int(mesh.faces.size()); ++f)
            for (int j = 0; j < 3; ++j) halfedge[{mesh.faces[f][j], mesh.faces[f][(j + 1) % 3]}] = {f, j};
        double worstP = 0, worstN = 0;
        const double tiny = std::ldexp(1.0, -20);
        for (const auto& [ab, fj] : halfedge) {
            const auto [g, k] = halfedge.at({ab.second, ab.first});
            for (double t : {0.0, tiny, 1.0 / 64, 0.13, 0.25, 0.5, 0.71, 1 - 1.0 / 64, 1 - tiny, 1.0}) {
                const Vec2 a = edgeUV(fj.second, t), b = edgeUV(k, 1 - t);
                const SurfacePoint pa = surface.evaluate(fj.first, a.x(), a.y()), pb = surface.evaluate(g, b.x(), b.y());
                const double ep = (pa.p - pb.p).norm(), en = (pa.normal() - pb.normal()).norm();
                EXPECT_LE(ep, 1e-12 * D) << name << " faces " << fj.first << "/" << g << " t " << t;
                EXPECT_LE(en, 1e-9) << name << " faces " << fj.first << "/" << g << " t " << t;
                worstP = std::max(worstP, ep / D);
                worstN = std::max(worstN, en);
            }
        }
        std::printf("[ exact shared edges ] %-11s position %.1e D, normal %.1e\n", name.c_str(), worstP, worstN);
    }
}

// Every evaluated point lies in the convex hull of its patch's patchPoints.
TEST(ExactEvaluator, PointsLieInPatchPointHull) {
    std::mt19937 rng(14);
    for (const auto& [name, mesh] : std::vector<std::pair<std::string, TriMesh>>{{"bipyramid3", makeBipyramid(3, 12)},
                                                                                 {"bipyramid7", makeBipyramid(7, 13)},
                                                                                 {"bipyramid12", makeBipyramid(12, 14)},
                                                                                 {"cuboid", makeCuboid(2, 1, 1)},
                                                                                 {"hand480", hand480()}}) {
        LimitSurface surface(mesh, options(kExact));
        const double D = surface.diameter();
        double worst = -1e300;
        for (int f = 0; f < surface.numPatches(); ++f) {
            const PatchInfo& info = surface.patch(f);
            const auto planes = hullPlanes(info.patchPoints, D);
            ASSERT_GE(planes.size(), 4u);
            std::vector<Vec2> uvs = randomUV(rng, 40);
            for (int e = 1; e <= 30; e += 3)
                for (int c = 0; c < 3; ++c) {
                    const double d = std::ldexp(1.0, -e);
                    const Vec2 corner = cornerUV(c), toward = Vec2(1.0 / 3, 1.0 / 3) - corner;
                    uvs.push_back(corner + d * toward);
                }
            uvs.insert(uvs.end(), {Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)});
            for (const Vec2& uv : uvs) {
                const Vec3 p = surface.position(f, uv.x(), uv.y());
                double outside = -1e300;  // signed distance to the hull, positive outside
                for (const auto& [n, offset] : planes) outside = std::max(outside, n.dot(p) - offset);
                EXPECT_LE(outside, 1e-10 * D) << name << " patch " << f << " uv " << uv.transpose();
                worst = std::max(worst, outside / D);
            }
        }
        std::printf("[ exact hulls ] %-11s max signed distance outside %.1e D\n", name.c_str(), worst);
    }
}

// At the apex of valence 3 and of valence 8: the limit point, the limit normal of the
// tangent masks sum cos(2 pi i / N) r_i, sum sin(2 pi i / N) r_i, finite first and NaN second
// derivatives; and the normals of nearby points converge to it.
TEST(ExactEvaluator, ExtraordinaryCornerUsesLimitMasks) {
    for (int n : {3, 8}) {
        const TriMesh mesh = makeBipyramid(n, 40 + n);
        LimitSurface surface(mesh, options(kExact));
        std::vector<Vec3> ring(mesh.points.begin(), mesh.points.begin() + n);  // counter-clockwise around apex n
        Vec3 t1 = Vec3::Zero(), t2 = Vec3::Zero();
        for (int i = 0; i < n; ++i) {
            t1 += std::cos(2 * M_PI * i / n) * ring[i];
            t2 += std::sin(2 * M_PI * i / n) * ring[i];
        }
        const Vec3 limitNormal = t1.cross(t2).normalized();
        const Vec3 limit = refLimitPoint(mesh.points[n], ring);
        double worstNear = 0;
        for (int f = 0; f < int(mesh.faces.size()); ++f) {
            if (mesh.faces[f][2] != n) continue;  // faces (i, i + 1, apex)
            const SurfacePoint s = surface.evaluate(f, 0, 1);
            EXPECT_LE((s.p - limit).norm(), 1e-13 * surface.diameter());
            EXPECT_TRUE(s.du.allFinite() && s.dv.allFinite());
            EXPECT_GT(s.du.norm(), 0);
            EXPECT_GT(s.dv.norm(), 0);
            EXPECT_TRUE(s.duu.array().isNaN().all() && s.duv.array().isNaN().all() && s.dvv.array().isNaN().all());
            EXPECT_LE((s.normal() - limitNormal).norm(), 1e-12) << "valence " << n << " patch " << f;
            const double d = std::ldexp(1.0, -40);
            const SurfacePoint near = surface.evaluate(f, d, 1 - 2 * d);
            EXPECT_TRUE(near.duu.allFinite() && near.duv.allFinite() && near.dvv.allFinite());
            worstNear = std::max(worstNear, (near.normal() - limitNormal).norm());
        }
        EXPECT_LE(worstNear, 1e-5);
        std::printf("[ exact EV corner ] valence %d: normal at 2^-40 from the EV differs by %.1e\n", n, worstNear);
    }
}

// Evaluations per second, single thread, position and all derivatives; informational.
TEST(ExactEvaluator, PrintsEvaluationRate) {
    const TriMesh mesh = hand480();
    std::mt19937 rng(15);
    const std::vector<Vec2> uvs = randomUV(rng, 64);
    for (auto evaluator : {kExact, kBfr}) {
        LimitSurface surface(mesh, options(evaluator));
        double checksum = 0;
        long count = 0;
        const auto start = std::chrono::steady_clock::now();
        for (int repeat = 0; repeat < 4; ++repeat)
            for (int f = 0; f < surface.numPatches(); ++f)
                for (const Vec2& uv : uvs) {
                    checksum += surface.evaluate(f, uv.x(), uv.y()).duu.x();
                    ++count;
                }
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::printf("[ evaluation rate ] %-5s %.2f M evaluations/s (%ld evaluations, checksum %.3g)\n",
                    evaluator == kExact ? "exact" : "Bfr", count / seconds * 1e-6, count, checksum);
    }
}

}  // namespace
