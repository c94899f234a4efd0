// The medial axis transform's teaching aids in core: a few inner medial balls whose union
// reconstructs the solid (medial/BallSelection.h), and which MA soup sets lfs
// (LfsOracle's side), checked against brute force on real runs.
#include "AxisTestUtil.h"

#include "medialoop/medial/BallSelection.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace medialoop;
using namespace axistest;

namespace {

MedialSphere ball(const Vec3& c, double r, SphereStatus status = SphereStatus::Converged) {
    MedialSphere s;
    s.centre = c;
    s.radius = r;
    s.status = status;
    return s;
}

// Points certainly inside the solid: on the segment from every K-th foot point to the centre
// of its inner maximal ball (the ball is empty, so the segment lies inside), at depths 30, 60
// and 90 % of the radius.
std::vector<Vec3> interiorPoints(const AxisRun& run, int k) {
    std::vector<Vec3> pts;
    for (std::size_t i = 0; i < run.foot.vertices.size(); i += std::size_t(k)) {
        const MedialSphere& s = run.spheres.inner[i];
        if (s.status != SphereStatus::Converged) continue;
        const Vec3& p = run.foot.vertices[i].geom.p;
        for (double t : {0.3, 0.6, 0.9}) pts.push_back(p + t * (s.centre - p));
    }
    return pts;
}

// Fraction of PTS inside the union of the first N balls of ORDER.
double coverage(const std::vector<Vec3>& pts, const std::vector<MedialSphere>& spheres, const std::vector<int>& order,
                std::size_t n) {
    std::size_t inside = 0;
    for (const Vec3& p : pts)
        for (std::size_t j = 0; j < std::min(n, order.size()); ++j) {
            const MedialSphere& s = spheres[std::size_t(order[j])];
            if ((p - s.centre).norm() <= s.radius) {
                ++inside;
                break;
            }
        }
    return double(inside) / double(pts.size());
}

// Closest point of triangle ABC to P (Ericson, Real-Time Collision Detection 5.1.5), written
// here independently of CGAL's AABB tree that the oracle uses.
Vec3 closestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0) return a;
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6) return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
    const double denom = 1 / (va + vb + vc);
    return a + ab * (vb * denom) + ac * (vc * denom);
}

double bruteDistance(const MedialSoup& soup, const Vec3& q) {
    double best = std::numeric_limits<double>::infinity();
    for (const Tri& t : soup.triangles)
        best = std::min(best, (q - closestOnTriangle(q, soup.points[std::size_t(t[0])], soup.points[std::size_t(t[1])],
                                                      soup.points[std::size_t(t[2])]))
                                  .squaredNorm());
    return std::sqrt(best);
}

}  // namespace

// Hand-made balls: largest first, a ball whose centre lies in a taken one waits for the next
// pass, non-converged and empty balls never come; every prefix is the same greedy choice.
TEST(BallSelection, GreedyOrderOnHandMadeBalls) {
    std::vector<MedialSphere> s;
    s.push_back(ball(Vec3(0, 0, 0), 1.0));                            // 0: largest
    s.push_back(ball(Vec3(0.6, 0, 0), 0.9));                          // 1: centre inside 0
    s.push_back(ball(Vec3(3, 0, 0), 0.8));                            // 2: apart
    s.push_back(ball(Vec3(6, 0, 0), 2.0, SphereStatus::Focal));       // 3: not converged
    s.push_back(ball(Vec3(9, 0, 0), 0.0));                            // 4: no radius
    s.push_back(ball(Vec3(0.8, 0, 0), 0.5));                          // 5: inside 0 and 1
    s.push_back(ball(Vec3(-3, 0, 0), 0.8));                           // 6: ties with 2, later index
    s.push_back(ball(Vec3(12, 0, 0), 3.0, SphereStatus::Unbounded));  // 7: outer-like, never
    const std::vector<int> all = coveringBallOrder(s, 100);
    // Pass 1: 0, 2, 6 (1 and 5 have their centres in ball 0). Pass 2 (taken radii halved):
    // 1 (0.6 from 0, outside 0.5); 5 is 0.2 from 1, inside its 0.45 and, in pass 3, its
    // 0.225; the last pass takes it.
    EXPECT_EQ(all, (std::vector<int>{0, 2, 6, 1, 5}));
    for (int n = 0; n <= 5; ++n) {
        const std::vector<int> prefix = coveringBallOrder(s, n);
        EXPECT_EQ(prefix, std::vector<int>(all.begin(), all.begin() + n)) << n;
    }
}

// On the torus (R = 3, r = 1) and the hand: the chosen balls are converged inner medial balls
// that stay inside the surface, and a few hundred of them cover nearly all interior points;
// more balls cover more.
class BallSelectionOnShapes : public ::testing::TestWithParam<std::pair<const char*, int>> {};

TEST_P(BallSelectionOnShapes, ChosenBallsAreInnerMedialBallsCoveringTheSolid) {
    const auto [name, level] = GetParam();
    const AxisRun& run = sharedAxis(name, level);
    const std::vector<MedialSphere>& inner = run.spheres.inner;
    const std::vector<int> order = coveringBallOrder(inner, 2000);
    ASSERT_GE(order.size(), 500u);
    ASSERT_LE(order.size(), 2000u);
    std::vector<char> seen(inner.size(), 0);
    // A dense tessellation of the limit surface: a vertex is never nearer to a centre than the
    // surface is, so no ball reaches more than tau past its nearest vertex.
    const Tessellation dense = tessellate(*run.surface, 12 - level);
    std::vector<Vec3> densePts;
    for (const auto& v : dense.vertices) densePts.push_back(v.geom.p);
    const PointIndex surfaceIndex(densePts);
    const double D = run.surface->diameter();
    double maxPoke = 0;
    for (int i : order) {
        ASSERT_GE(i, 0);
        ASSERT_LT(std::size_t(i), inner.size());
        EXPECT_FALSE(seen[std::size_t(i)]) << "ball " << i << " twice";
        seen[std::size_t(i)] = 1;
        const MedialSphere& s = inner[std::size_t(i)];
        EXPECT_EQ(s.status, SphereStatus::Converged);
        // An inner ball: its centre is on the inner side of its foot point's tangent plane.
        const SurfaceSample& f = run.foot.vertices[std::size_t(i)];
        EXPECT_LT((s.centre - f.geom.p).dot(f.geom.normal()), 0) << "ball " << i << " is not an inner ball";
        maxPoke = std::max(maxPoke, s.radius - surfaceIndex.nearestDistance(s.centre));
    }
    EXPECT_LT(maxPoke, 1e-4 * D) << "a chosen ball pokes out of the surface";
    // Largest first: the first ball is the largest converged inner ball.
    double largest = 0;
    for (const MedialSphere& s : inner)
        if (s.status == SphereStatus::Converged) largest = std::max(largest, s.radius);
    EXPECT_EQ(inner[std::size_t(order[0])].radius, largest);
    const std::vector<Vec3> pts = interiorPoints(run, 7);
    ASSERT_GT(pts.size(), 300u);
    const double c1 = coverage(pts, inner, order, 1), c20 = coverage(pts, inner, order, 20),
                 c200 = coverage(pts, inner, order, 200), c2000 = coverage(pts, inner, order, 2000);
    std::printf("%s: coverage 1: %.3f, 20: %.3f, 200: %.3f, %zu: %.3f\n", name, c1, c20, c200, order.size(), c2000);
    EXPECT_LT(c1, c20);
    EXPECT_LT(c20, c200);
    EXPECT_LE(c200, c2000);
    EXPECT_GT(c200, 0.85) << "200 balls should cover most of the solid";
    EXPECT_GT(c2000, 0.97);
}

INSTANTIATE_TEST_SUITE_P(Shapes, BallSelectionOnShapes,
                         ::testing::Values(std::make_pair("torus", 3), std::make_pair("hand480", 2)));

// lfs and its side from the oracle against brute-force distances to both soups, at a sample of
// display-like vertices of the hand (fingers: both soups set lfs somewhere).
TEST(LfsSide, AgreesWithBruteForceDistancesToTheTwoSoups) {
    const AxisRun& run = sharedAxis("hand480", 2);
    const Tessellation t = tessellate(*run.surface, 4);
    std::vector<Vec3> q;
    for (std::size_t i = 0; i < t.vertices.size(); i += 13) q.push_back(t.vertices[i].geom.p);
    ASSERT_GT(q.size(), 150u);
    std::vector<LfsSide> side;
    const std::vector<double> lfs = run.lfs->lfs(q, side);
    ASSERT_EQ(lfs.size(), q.size());
    ASSERT_EQ(side.size(), q.size());
    EXPECT_EQ(lfs, run.lfs->lfs(q)) << "the side changes no lfs value";
    const double D = run.surface->diameter();
    int inner = 0, outer = 0, checked = 0;
    for (std::size_t i = 0; i < q.size(); ++i) {
        const double di = bruteDistance(run.axis.inner, q[i]), dout = bruteDistance(run.axis.outer, q[i]);
        EXPECT_NEAR(lfs[i], std::min(di, dout), 1e-9 * D) << i;
        LfsSide one;
        EXPECT_EQ(run.lfs->lfs(q[i], one), lfs[i]);
        EXPECT_EQ(one, side[i]);
        (side[i] == LfsSide::Inner ? inner : outer)++;
        if (std::abs(di - dout) < 1e-9 * D) continue;  // a tie either way
        ++checked;
        EXPECT_EQ(side[i], di < dout ? LfsSide::Inner : LfsSide::Outer) << i << ": inner " << di << ", outer " << dout;
    }
    EXPECT_GT(checked, int(q.size()) - 3);
    EXPECT_GT(inner, 10) << "the inner soup sets lfs across the palm and fingers";
    EXPECT_GT(outer, 10) << "the outer soup sets lfs between the fingers";
}
