// Reconstruction error (sampling/ReconstructionError.h) against known answers: a tessellation
// of the limit surface pushed out along its exact normals by a known distance d must report d
// in both directions, and the unmoved tessellation's vertices read as a sampling must report
// the eps that a brute-force scan finds.
#include "AxisTestUtil.h"

#include "medialoop/base/Errors.h"
#include "medialoop/mesh/ShapeGenerators.h"
#include "medialoop/sampling/ReconstructionError.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace medialoop;
using namespace axistest;

namespace {

TriMesh offsetTessellation(const Tessellation& t, double d) {
    TriMesh m = t.mesh();
    for (std::size_t i = 0; i < m.points.size(); ++i) m.points[i] += d * t.vertices[i].geom.normal();
    return m;
}

}  // namespace

TEST(ReconstructionError, RecoversAKnownNormalOffsetInBothDirections) {
    // Torus R = 3, r = 1: the offset stays far below the smallest radius of curvature (1).
    const AxisRun run = runAxis(makeTorus(3.0, 1.0, 24, 12), 3);
    const double D = run.surface->diameter();
    const Tessellation t = tessellate(*run.surface, 12);
    ReconstructionErrorOptions o;
    o.candidateSamples = 40000;
    o.surfaceLevel = 8;
    o.tauMesh = 1e-9 * D;
    for (double sign : {+1.0, -1.0}) {
        const double d = sign * 0.01 * D;
        const ReconstructionError e = measureReconstructionError(*run.bvh, run.lfs.get(), offsetTessellation(t, d), o);
        SCOPED_TRACE("offset " + std::to_string(d / D) + " D");
        EXPECT_NEAR(e.candidateToSurface.mean, std::abs(d), 0.01 * std::abs(d));
        EXPECT_NEAR(e.candidateToSurface.rms, std::abs(d), 0.01 * std::abs(d));
        EXPECT_NEAR(e.surfaceToCandidate.mean, std::abs(d), 0.01 * std::abs(d));
        EXPECT_LT(e.candidateToSurface.hausdorff, 1.05 * std::abs(d));
        EXPECT_GT(e.candidateToSurface.hausdorff, std::abs(d));  // flat triangles bulge out or in
        EXPECT_EQ(e.candidateToSurface.distances.size(), o.candidateSamples);
        // Seeded sampling: the same numbers again.
        const ReconstructionError again = measureReconstructionError(*run.bvh, run.lfs.get(), offsetTessellation(t, d), o);
        EXPECT_EQ(again.candidateToSurface.rms, e.candidateToSurface.rms);
    }
}

TEST(ReconstructionError, VertexEpsIsTheBruteForceMaximumAndShrinksWithFinerSamplings) {
    const AxisRun run = runAxis(loadControlMesh(asset("hand480.off")).mesh, 3);
    ReconstructionErrorOptions o;
    o.candidateSamples = 2000;
    o.surfaceLevel = 6;
    double previous = std::numeric_limits<double>::infinity();
    for (int level : {1, 2, 4}) {
        const Tessellation t = tessellate(*run.surface, level);
        const TriMesh candidate = t.mesh();
        const ReconstructionError e = measureReconstructionError(*run.bvh, run.lfs.get(), candidate, o);
        // Brute force over the same surface samples.
        const Tessellation fine = tessellate(*run.surface, o.surfaceLevel);
        double worst = 0;
        for (const SurfaceSample& s : fine.vertices) {
            double d = std::numeric_limits<double>::infinity();
            for (const Vec3& v : candidate.points) d = std::min(d, (v - s.geom.p).norm());
            worst = std::max(worst, d / run.lfs->lfs(s.geom.p));
        }
        EXPECT_NEAR(e.vertexEps, worst, 1e-12 * worst) << "level " << level;
        EXPECT_LT(e.vertexEps, previous) << "level " << level;
        previous = e.vertexEps;
        // Vertices on the surface: the candidate's vertices are at distance 0 from it.
        EXPECT_LT(e.surfaceToCandidate.distances[0], 1e-12 * run.surface->diameter());
    }
}

TEST(ReconstructionError, RefusesEmptyAndNonFiniteCandidates) {
    const AxisRun run = runAxis(makeTorus(3.0, 1.0, 12, 6), 2);
    TriMesh empty;
    EXPECT_THROW(measureReconstructionError(*run.bvh, run.lfs.get(), empty, {}), InputError);
    TriMesh bad = tessellate(*run.surface, 2).mesh();
    bad.points[3].x() = std::nan("");
    EXPECT_THROW(measureReconstructionError(*run.bvh, run.lfs.get(), bad, {}), InputError);
}
