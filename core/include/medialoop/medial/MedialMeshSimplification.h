#pragma once
// Simplification of a medial mesh (MedialMesh.h) to fewer spheres by edge contraction with
// Q-MAT's sphere quadric error (Li, Wang, Xu et al. 2015): each triangle's slab has two planes
// tangent to its three spheres, and a sphere s = (c, r) is charged (n . (c - p) + r)^2 for each
// plane (n, p) of the triangles around it, which is zero when s touches that plane from inside.
// An edge contracts into the sphere that minimises the sum of its two ends' quadrics.
//
// Topology: an edge ab contracts only when it satisfies the link condition of Dey, Edelsbrunner,
// Guha and Nekhayev (every common neighbour x of a and b spans a triangle abx, and no edge xy has
// both axy and bxy), which keeps the homotopy type of a simplicial complex (Attali, Lieutier and
// Salinas 2011): the simplified mesh has the full mesh's Euler characteristic and components.
// No contraction makes two triangles cross (exact test against the triangles nearby, in a grid),
// so a mesh without crossings stays without.
// Rims and junction curves (edges in one or in three or more triangles) weigh boundaryWeight
// times more in the quadrics, so the contractions follow them rather than cut across them.
#include "medialoop/medial/MedialMesh.h"

namespace medialoop {

struct MedialSimplificationOptions {
    int targetVertices = 100;
    double boundaryWeight = 10;
    // Added to each quadric as REGULARISATION * |s - s0|^2 (s0 the original sphere): keeps the
    // 4x4 system solvable where the planes do not pin a sphere (a lone edge).
    double regularisation = 1e-3;
};

struct MedialSimplificationStatistics {
    int contractions = 0;
    int refusedByLink = 0;      // contractions the link condition refused (each later retried)
    int refusedByCrossing = 0;  // contractions that would have made two triangles cross
    bool reachedTarget = false;  // false: every remaining edge fails the link condition
};

// Vertices keep the foot point and status of the sphere they started from (the end that stays);
// their centre and radius are the quadrics' optimum.
MedialMesh simplifyMedialMesh(const MedialMesh& mesh, const MedialSimplificationOptions& options,
                              MedialSimplificationStatistics* statistics = nullptr, const CancelToken* cancel = nullptr);

}  // namespace medialoop
