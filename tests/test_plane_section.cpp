// Plane sections (base/PlaneSection.h) and the slice view's medial discs
// (medial/SliceDiscs.h) on shapes whose sections are known in closed form.
#include "medialoop/base/PlaneSection.h"
#include "medialoop/medial/SliceDiscs.h"
#include "medialoop/mesh/ShapeGenerators.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace medialoop;

namespace {

// Signed area of a closed polyline in the plane's (u, v) axes (shoelace): wrong chaining
// (points out of order) changes it, the orientation its sign.
double planeArea(const SectionPolyline& line, const Plane& plane) {
    Vec3 u, v;
    planeAxes(plane, u, v);
    double a = 0;
    for (std::size_t i = 0; i < line.points.size(); ++i) {
        const Vec3& p = line.points[i];
        const Vec3& q = line.points[(i + 1) % line.points.size()];
        a += u.dot(p) * v.dot(q) - u.dot(q) * v.dot(p);
    }
    return 0.5 * a;
}

double perimeter(const SectionPolyline& line) {
    double l = 0;
    for (std::size_t i = 0; i < line.points.size(); ++i)
        l += (line.points[(i + 1) % line.points.size()] - line.points[i]).norm();
    return l;
}

TEST(PlaneSection, IcosphereCutAtHeightHIsOneClosedCircleOfRadiusSqrtOneMinusHSquared) {
    const TriMesh ico = makeIcosphere(4);
    // Section points lie on edges; a chord of the unit sphere is nearest to the centre at its
    // midpoint, so every point's norm is in [1 - sag, 1] with sag from the longest edge.
    double sag = 0;
    for (const Tri& t : ico.faces)
        for (int k = 0; k < 3; ++k)
            sag = std::max(sag, 1.0 - (0.5 * (ico.points[std::size_t(t[std::size_t(k)])] +
                                             ico.points[std::size_t(t[std::size_t((k + 1) % 3)])]))
                                          .norm());
    ASSERT_GT(sag, 0);
    ASSERT_LT(sag, 0.01);
    for (double h : {0.0, 0.31, -0.62, 0.9}) {
        SCOPED_TRACE("h = " + std::to_string(h));
        const Plane plane{Vec3(0.3, -0.2, 1.0).normalized(), h};
        const PlaneSection s = sectionTriangles(ico.points, ico.faces, plane);
        ASSERT_EQ(s.polylines.size(), 1u);
        const SectionPolyline& c = s.polylines[0];
        EXPECT_TRUE(c.closed);
        EXPECT_EQ(c.points.size(), s.segments) << "a closed curve: as many points as segments";
        const double rho = std::sqrt(1 - h * h), rhoMin = std::sqrt((1 - sag) * (1 - sag) - h * h);
        const Vec3 centre = h * plane.normal;
        for (const Vec3& p : c.points) {
            EXPECT_NEAR(plane.distance(p), 0.0, 1e-12);
            const double r = (p - centre).norm();
            EXPECT_LE(r, rho + 1e-12);
            EXPECT_GE(r, rhoMin - 1e-12);
        }
        // In order around the circle: the polygon's area and length are the circle's.
        EXPECT_NEAR(std::abs(planeArea(c, plane)), M_PI * rho * rho, 2 * M_PI * rho * (rho - rhoMin) + 1e-9);
        EXPECT_NEAR(perimeter(c), 2 * M_PI * rho, 0.01 * 2 * M_PI * rho);
    }
}

TEST(PlaneSection, CubeCutIsASquare) {
    const TriMesh cube = makeCuboid(2, 2, 2);
    const Plane plane{Vec3::UnitZ(), 0.3};
    const PlaneSection s = sectionTriangles(cube.points, cube.faces, plane);
    ASSERT_EQ(s.polylines.size(), 1u);
    const SectionPolyline& c = s.polylines[0];
    EXPECT_TRUE(c.closed);
    int corners = 0;
    for (const Vec3& p : c.points) {
        EXPECT_NEAR(p.z(), 0.3, 1e-12);
        EXPECT_NEAR(std::max(std::abs(p.x()), std::abs(p.y())), 1.0, 1e-12) << "on the square's sides";
        if (std::abs(std::abs(p.x()) - 1) < 1e-12 && std::abs(std::abs(p.y()) - 1) < 1e-12) ++corners;
    }
    EXPECT_EQ(corners, 4);
    EXPECT_NEAR(std::abs(planeArea(c, plane)), 4.0, 1e-12);
    EXPECT_NEAR(perimeter(c), 8.0, 1e-12);
}

// The plane through four vertices of an octahedron: a vertex on the plane counts as above,
// so the cut is still one closed square through them, not points or doubled segments.
TEST(PlaneSection, PlaneThroughVerticesGivesOneClosedCurve) {
    const std::vector<Vec3> p = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    std::vector<Tri> f;
    for (int i = 0; i < 4; ++i) {
        const int j = (i + 1) % 4;
        f.push_back({i, j, 4});
        f.push_back({j, i, 5});
    }
    const Plane plane{Vec3::UnitZ(), 0.0};
    const PlaneSection s = sectionTriangles(p, f, plane);
    ASSERT_EQ(s.polylines.size(), 1u);
    EXPECT_TRUE(s.polylines[0].closed);
    EXPECT_EQ(s.polylines[0].points.size(), 4u);
    EXPECT_NEAR(std::abs(planeArea(s.polylines[0], plane)), 2.0, 1e-12);
}

// An open strip (a soup with boundary) gives one open chain from end to end; a fan of three
// triangles on one edge stops the chains at it (non-manifold edge).
TEST(PlaneSection, SoupBoundaryAndNonManifoldEdgesGiveOpenChains) {
    std::vector<Vec3> p;
    std::vector<Tri> f;
    for (int i = 0; i <= 5; ++i) {
        p.emplace_back(i, 0, -1);
        p.emplace_back(i, 0, 1);
    }
    for (int i = 0; i < 5; ++i) {
        f.push_back({2 * i, 2 * i + 2, 2 * i + 1});
        f.push_back({2 * i + 1, 2 * i + 2, 2 * i + 3});
    }
    const Plane plane{Vec3::UnitZ(), 0.25};
    PlaneSection s = sectionTriangles(p, f, plane);
    ASSERT_EQ(s.polylines.size(), 1u);
    EXPECT_FALSE(s.polylines[0].closed);
    EXPECT_EQ(s.polylines[0].points.size(), 11u);
    EXPECT_NEAR(perimeter(s.polylines[0]) - (s.polylines[0].points.back() - s.polylines[0].points.front()).norm(), 5.0,
                1e-12);
    // Three fins on the edge (0, 1).
    const std::vector<Vec3> q = {{0, 0, -1}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {-1, -1, 0}};
    const std::vector<Tri> g = {{0, 1, 2}, {0, 1, 3}, {0, 1, 4}};
    s = sectionTriangles(q, g, plane);
    EXPECT_EQ(s.segments, 3u);
    ASSERT_EQ(s.polylines.size(), 3u);
    for (const auto& l : s.polylines) {
        EXPECT_FALSE(l.closed);
        EXPECT_EQ(l.points.size(), 2u);
    }
}

TEST(PlaneSection, NoCutWhenThePlaneMisses) {
    const TriMesh ico = makeIcosphere(2);
    EXPECT_TRUE(sectionTriangles(ico.points, ico.faces, Plane{Vec3::UnitX(), 1.5}).polylines.empty());
}

TEST(PlaneSection, SpherePlaneCircleHasRadiusSqrtRSquaredMinusDSquared) {
    const Plane plane{Vec3(1, 2, 2) / 3.0, 0.5};
    const Vec3 c(1, -1, 2);  // 0.5 above the plane
    const double d = plane.distance(c);
    const auto circle = sectionSphere(c, 2.0, plane);
    ASSERT_TRUE(circle);
    ASSERT_NEAR(d, 0.5, 1e-14);
    EXPECT_NEAR(circle->radius, std::sqrt(4.0 - 0.25), 1e-14);
    EXPECT_NEAR(plane.distance(circle->centre), 0.0, 1e-14);
    EXPECT_NEAR((circle->centre - c).cross(plane.normal).norm(), 0.0, 1e-14) << "the centre's projection";
    EXPECT_FALSE(sectionSphere(c, std::abs(d) * 0.99, plane));
    EXPECT_FALSE(sectionSphere(c, std::abs(d), plane)) << "tangent: no disc";
}

TEST(PlaneSection, PlaneAxesAreOrthonormalAndRightHanded) {
    for (const Vec3& n : {Vec3(0, 0, 1), Vec3(0, 0, -1), Vec3(1, 0, 0), Vec3(0.2, -0.7, 0.4).normalized()}) {
        Vec3 u, v;
        planeAxes(Plane{n, 0.0}, u, v);
        EXPECT_NEAR(u.norm(), 1.0, 1e-14);
        EXPECT_NEAR(v.norm(), 1.0, 1e-14);
        EXPECT_NEAR(u.dot(n), 0.0, 1e-14);
        EXPECT_NEAR(v.dot(n), 0.0, 1e-14);
        EXPECT_NEAR((u.cross(v) - n).norm(), 0.0, 1e-14);
        if (std::abs(n.z()) < 0.9) {
            EXPECT_GT(v.z(), 0) << "up stays up";
        }
    }
}

// Foot points on the unit sphere with every inner sphere the unit ball: the discs are the
// section circle, the foot points within the band and spread around it.
TEST(SliceDiscs, UnitSphereDiscsAreTheSectionCircleAndSpreadOut) {
    const TriMesh ico = makeIcosphere(4);
    Tessellation foot;
    foot.triangles = ico.faces;
    MedialSpheres spheres;
    for (const Vec3& p : ico.points) {
        SurfaceSample s;
        s.geom.p = p;
        s.geom.du = s.geom.dv = s.geom.duu = s.geom.duv = s.geom.dvv = Vec3::Zero();
        foot.vertices.push_back(s);
        MedialSphere in;
        in.radius = 1;
        spheres.inner.push_back(in);
        MedialSphere out;
        out.status = SphereStatus::Unbounded;
        out.radius = 1e6;
        spheres.outer.push_back(out);
    }
    const double h = 0.2;
    const Plane plane{Vec3::UnitZ(), h};
    SliceDiscOptions o;
    o.band = 0.05;
    o.maxCount = 8;
    const std::vector<SliceDisc> discs = sliceDiscs(foot, spheres, plane, o);
    ASSERT_EQ(discs.size(), 8u);
    double minGap = 1e9;
    for (std::size_t i = 0; i < discs.size(); ++i) {
        EXPECT_LE(std::abs(discs[i].foot.z() - h), o.band);
        ASSERT_TRUE(discs[i].inner);
        EXPECT_FALSE(discs[i].outer) << "unbounded outer spheres have no disc";
        EXPECT_NEAR(discs[i].inner->radius, std::sqrt(1 - h * h), 1e-12);
        EXPECT_NEAR((discs[i].inner->centre - Vec3(0, 0, h)).norm(), 0.0, 1e-12);
        for (std::size_t j = 0; j < i; ++j) minGap = std::min(minGap, (discs[i].foot - discs[j].foot).norm());
    }
    // Eight points around a circle of radius ~0.98, farthest-point spread: no two closer than
    // half the even spacing (2 pi 0.98 / 8 = 0.77).
    EXPECT_GT(minGap, 0.38);
    o.maxCount = 1000;
    const std::size_t all = sliceDiscs(foot, spheres, plane, o).size();
    EXPECT_GT(all, 8u);
    EXPECT_LT(all, foot.vertices.size() / 4);
    // The picked foot point far from the plane: its sphere still cut, no band applies.
    const SliceDisc top = sliceDiscAt(foot, spheres, plane, 0);
    EXPECT_EQ(top.footVertex, 0);
    EXPECT_TRUE(top.inner);
}

}  // namespace
