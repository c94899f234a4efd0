#pragma once
// The seed's torus study (ch. 5.2.3, Figs. 5.9, 5.11): the Loop limit surface of a regular
// torus triangulation (makeTorus, every valence 6) against the analytic torus, and its inner
// medial axis against the analytic circle of radius R.
//
// Why the limit surface lies inside: a regular Loop limit surface is the quartic box spline of
// its control points. For control points sampled from a smooth X(s, t) on a grid of spacing
// (h_s, h_t) with diagonals along (1, 1), the box spline reproduces linear functions and
// shifts a quadratic by its second moments, so to leading order the limit surface is
// X + (h_s^2 X_ss + h_t^2 X_tt + h_s h_t X_st) / 6 (the limit mask 1/2, 6 x 1/12 gives the
// same at the vertices). On the torus X(u, v) = ((R + r cos v) cos u, (R + r cos v) sin u,
// r sin v) the normal components are n.X_uu = -(R + r cos v) cos v, n.X_vv = -r, n.X_uv = 0:
// the normal offset is -(h_u^2 (R + r cos v) cos v + h_v^2 r) / 6, negative for every v when
// h_v^2 r > h_u^2 (R - r) (TORUS128x64: between -0.0032 at the outer and -0.0008 at the inner
// equator). The cos v term moves the tube's centre by -h_u^2 R / 6 toward the axis and the
// cos^2 v term makes the section an ellipse longer in z by h_u^2 r / 3, whose medial axis is
// a segment on the major axis of half-length about twice that difference.
#include "medialoop/base/PlaneSection.h"
#include "medialoop/medial/MedialAxis.h"

#include <vector>

namespace medialoop {

class PatchBvh;

// Signed distance from P to the torus of revolution about the z axis (negative inside).
double torusSignedDistance(const Vec3& p, double R, double r);

// The leading-order normal offset above of the limit surface of makeTorus(R, r, NU, NV) at
// tube angle V (negative: inside the torus).
double loopTorusOffset(double R, double r, int nu, int nv, double v);

// Its inner MA in the x-z half-plane x > 0, to leading order: the segment x = R + shift,
// |z| <= halfLength.
struct TorusMedialSegment {
    double shift = 0;       // -h_u^2 R / 6
    double halfLength = 0;  // h_u^2 r / 3
};
TorusMedialSegment loopTorusMedialSegment(double R, double r, int nu, int nv);

// Distance from the point (x, z) of the x-z plane to that segment placed at (R + shift, 0).
double distanceToSegment(const TorusMedialSegment& s, double R, double x, double z);

// Where the limit surface crosses N rays CENTRE + t (cos a A + sin a B), a = 2 pi k / N, each
// found by Newton on the signed distance along the ray (closest points from BVH) from t =
// START until it changes by less than TOLERANCE. A and B are orthonormal. Throws InputError if
// a ray runs nearly tangent to the surface or fails to converge.
std::vector<Vec3> raySection(const PatchBvh& bvh, const Vec3& centre, const Vec3& a, const Vec3& b, int n, double start,
                             double tolerance, const CancelToken* cancel = nullptr);

// The points where SOUP's triangles cross PLANE (every polyline point of their section).
std::vector<Vec3> soupSection(const MedialSoup& soup, const Plane& plane);

}  // namespace medialoop
