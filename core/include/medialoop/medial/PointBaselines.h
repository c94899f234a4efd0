#pragma once
// The medial-axis methods a user would otherwise pick, run on exactly the project's foot
// points (positions and exact normals of the level-l tessellation), so that every comparison
// is at equal input. Both return MedialSpheres like the smooth method (one inner and one outer
// sphere per foot point), so the soups, the lfs oracle and every writer take them unchanged.
//
// - Voronoi poles (Amenta, Choi, Kolluri 2001; the core of power crust): the Voronoi vertices
//   of a sample farthest from it on the inner (-n) and the outer (+n) side, from CGAL's 3D
//   Delaunay triangulation; a sample on the convex hull has an unbounded outer Voronoi cell.
//   Circumcentres of slivers (coplanar samples) farther than D inside, or than the unbounded
//   radius outside, are not poles.
// - Shrinking ball on points (Ma, Bae, Choi, Ruan 2012): the ball tangent at the sample
//   shrinks until no other sample lies inside, nearest samples from a CGAL kd-tree.
// Their spheres are empty of SAMPLES only: the surface between samples may cut them.
#include "medialoop/medial/MedialSpheres.h"

namespace medialoop {

MedialSpheres voronoiPoles(const Tessellation& foot, double diameter, const ProgressCallback& progress = {},
                           const CancelToken* cancel = nullptr);

// TAU: stop when the ball's radius changes by less than this (absolute).
MedialSpheres shrinkingBallOnPoints(const Tessellation& foot, double diameter, double tau,
                                    const ProgressCallback& progress = {}, const CancelToken* cancel = nullptr);

}  // namespace medialoop
