#pragma once
// Convergence of medial points at the lifted control vertices (seed ch. 5.1.1): tessellation
// vertex i is control vertex i lifted to the limit surface at every level (Tessellation.h's
// canonical order), so its foot point is the same point at every level and tolerance, and the
// medial points there can be compared one by one across runs: against the finest level (what
// the level changes: the neighbour a sphere search starts from, and for the point baselines
// the samples themselves) or against the smallest tolerance (seed Figs. 5.2, 5.3).
#include "medialoop/medial/MedialSpheres.h"

#include <vector>

namespace medialoop {

// The foot points and both spheres of the control vertices 0 .. V-1.
struct ControlVertexSpheres {
    std::vector<SurfaceSample> foot;
    std::vector<MedialSphere> inner, outer;
};

// The first V = surface control vertices of a run's foot points and spheres (the tessellation
// keeps them first, also when graded toward singular EVs).
ControlVertexSpheres controlVertexSpheres(const Tessellation& foot, const MedialSpheres& spheres, int controlVertices);

// Both spheres grown at every control vertex, each from scratch (no neighbour start), so the
// result depends on OPTIONS only; parallel, deterministic.
ControlVertexSpheres growControlVertexSpheres(const LimitSurface& surface, const PatchBvh& bvh,
                                              const MedialSphereOptions& options, const CancelToken* cancel = nullptr);

struct MedialPointDeviation {
    int vertex = 0;
    int side = -1;             // -1 inner, +1 outer
    double deviation = 0;      // |centre - reference centre|
    double radiusGradient = 0; // |grad_q R| of the reference sphere (RadiusSensitivity.h)
    SphereStatus status = SphereStatus::Converged;  // of the reference sphere
};

// |c - c_ref| per control vertex and side; pairs where either sphere is unbounded are left out.
std::vector<MedialPointDeviation> medialPointDeviations(const ControlVertexSpheres& run, const ControlVertexSpheres& ref);

// Root mean square of the deviations (0 for none).
double rmsDeviation(const std::vector<MedialPointDeviation>& d);

}  // namespace medialoop
