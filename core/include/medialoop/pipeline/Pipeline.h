#pragma once
// The whole pipeline (mesh -> surface -> foot points -> spheres -> MA soups -> lfs ->
// eps-samples -> triangulation) with per-stage progress, cancellation and reuse of every
// stage whose inputs did not change. PipelineWorker.h runs it in a background thread.
#include "medialoop/medial/LfsOracle.h"
#include "medialoop/medial/LfsRefinement.h"
#include "medialoop/medial/MedialMesh.h"
#include "medialoop/mesh/MeshValidation.h"
#include "medialoop/sampling/EpsSampling.h"
#include "medialoop/sampling/TessellationRates.h"
#include "medialoop/surface/SelfIntersection.h"
#include "medialoop/surface/SurfaceCurvature.h"

#include <functional>
#include <memory>
#include <string>

namespace medialoop {

class PatchBvh;
struct EpsSampling;

// How the medial spheres are found: the project's smooth method (maximal empty tangent balls
// of the limit surface) or a baseline on the same foot points (medial/PointBaselines.h).
// PowerShape has the Voronoi poles' spheres, and its MA soups are power crust's medial complex
// of those poles (medial/PowerShape.h) instead of the tessellation's triangles.
enum class MedialMethod { Smooth, VoronoiPoles, ShrinkingPoints, PowerShape };
constexpr MedialMethod kMedialMethods[] = {MedialMethod::Smooth, MedialMethod::VoronoiPoles,
                                           MedialMethod::ShrinkingPoints, MedialMethod::PowerShape};
const char* toString(MedialMethod m);  // "smooth", "poles", "shrinking-points", "power-shape"
MedialMethod parseMedialMethod(const std::string& name);  // throws InputError

struct PipelineParams {
    std::string meshPath;
    int level = 4;            // l: foot-point tessellation level
    int singularRings = 6;    // foot-point rings toward singular EVs (SingularGrading.h), 0: uniform
    int startLevel = 16;      // l': Newton start values
    int tolExp = 6;           // m: tau_mesh = D 10^-m
    double eps = 0.5;         // eps in (0, 1]
    EpsCriterion criterion = EpsCriterion::Tight;  // when a sub-patch is done (EpsSampling.h)
    double delta = 0;         // radius of the unproven disks around singular EVs, in units of D (0: 1000 tau)
    int approxLevelSmooth = 6;
    LimitSurface::Evaluator evaluator = LimitSurface::Evaluator::Bfr;  // Bfr (Gregory caps) or exact Loop
    bool computeAxis = true;
    bool computeSampling = true;
    // Also the per-patch tessellation rates at eps (TessellationRates.h, from the minimum lfs,
    // certified), for viewers that colour the surface by rate.
    bool computeRates = false;
    // Also both sides' clean medial meshes (medial/MedialMesh.h), for viewers; with
    // medialMeshSpheres > 0 also the inner one simplified to that many spheres and its envelope.
    bool computeMedialMesh = false;
    int medialMeshSpheres = 0;
    // Pruned where the spheres see their two touch points under less than this many degrees
    // (MedialMeshPruning.h); 0: not pruned.
    double medialMeshPruneAngle = 30.0;
    bool useCache = true;
    // Also the patch BVH when the spheres come from the cache (or a baseline), so that a
    // viewer can trace one sphere's search (SphereGrowthTrace) on any run.
    bool needPatchBvh = false;
    std::string cacheDir;     // empty: default cache folder
    RadiusSearch search = RadiusSearch::ShrinkingBall;
    double nearFocalAccuracy = 1e-3;  // MedialSphereOptions::nearFocalAccuracy (0: off)
    // > 0: estimate the soups' relative lfs error eta, refine the foot points where it is
    // above this target (medial/LfsRefinement.h), and measure lfs as distance / (1 + eta).
    // Not at l = 1 (no coarser level inside it) nor for the baselines. 0: off, lfs is the
    // distance to the uniform soups (up to 1.4x the true lfs at thin features, issue 21).
    double lfsErrorTarget = 0.02;
    MedialMethod method = MedialMethod::Smooth;
    int displayLevel = 0;     // > 0: also a tessellation at this level and lfs at its vertices
    // > 0: refuse, before tessellating, a level l whose foot points (V + E(l-1) + F(l-1)(l-2)/2)
    // would be more than this (error and sizeLimitReached; axis --level 128 on a 400-face mesh
    // is 3.3 M foot points, most of an hour). 0: no limit.
    long maxFootPoints = 0;
    // > 0: refuse, before sampling, an eps (for the eps-sampling and the rates) whose size
    // estimate (EpsSizeEstimate.h) is above this many triangles (error and sizeLimitReached).
    double maxEpsTriangles = 0;
    // Sub-triangles the eps-sampling may test (EpsSamplingOptions::maxSubTriangles): > 0 this
    // many, 0 no limit, kEpsLimitFromEstimate the budget of its size estimate (EpsSizeEstimate.h).
    long epsSubTriangleLimit = kEpsLimitFromEstimate;
    static constexpr long kEpsLimitFromEstimate = -1;
};

// Immutable snapshot: fields are filled stage by stage; a null field is not (yet) computed.
struct PipelineResult {
    PipelineParams params;
    std::shared_ptr<const ValidatedMesh> mesh;
    std::shared_ptr<const LimitSurface> surface;
    // The limit surface checked for self-intersections (a fold: MA and lfs are not defined);
    // when it has any, mesh->warnings says so too.
    std::shared_ptr<const SelfIntersectionReport> selfIntersection;
    std::shared_ptr<const PatchBvh> bvh;
    std::shared_ptr<const Tessellation> foot;
    std::shared_ptr<const MedialSpheres> spheres;
    std::shared_ptr<const MedialAxis> axis;
    std::shared_ptr<const LfsOracle> lfs;
    std::shared_ptr<const LfsRefinement> lfsRefinement;  // PipelineParams::lfsErrorTarget > 0
    std::shared_ptr<const EpsSampling> eps;
    std::shared_ptr<const TessellationRates> rates;  // PipelineParams::computeRates
    std::shared_ptr<const MedialMesh> medialMeshInner, medialMeshOuter;  // PipelineParams::computeMedialMesh
    std::shared_ptr<const MedialMesh> medialMeshSimplified;  // PipelineParams::medialMeshSpheres
    std::shared_ptr<const TriMesh> medialEnvelope;  // its spheres, cones and slabs (medialEnvelopeMesh)
    // For viewers (PipelineParams::displayLevel): computed here so that no UI thread waits.
    std::shared_ptr<const Tessellation> display;
    std::shared_ptr<const std::vector<double>> displayLfs;  // per display vertex, with lfs
    // Per display vertex, which MA soup sets its lfs (from the same queries as displayLfs).
    std::shared_ptr<const std::vector<LfsSide>> displayLfsSide;
    // Per display vertex, from its stored derivatives (curvature colourings of the surface).
    std::shared_ptr<const std::vector<SurfaceCurvature>> displayCurvature;
    bool axisFromCache = false;
    std::vector<std::pair<std::string, double>> timings;  // stage -> seconds, in order
    std::string error;        // set when a stage failed (e.g. the mesh's validation message)
    bool cancelled = false;   // stopped by its CancelToken (error then says so too)
    bool epsLimitReached = false;  // the eps-sampling hit params.epsSubTriangleLimit (error says so)
    bool sizeLimitReached = false; // the foot level or eps is above params.maxFootPoints / maxEpsTriangles (error says so)
    bool finished = false;    // all requested stages done (or failed)
};

// Throws InputError naming the first parameter of P outside core's ranges (what runPipeline
// checks first), so that a viewer can refuse a run and keep its last good result.
void checkPipelineParams(const PipelineParams& p);

// Whether runPipeline estimates (and refines to) PARAMS.lfsErrorTarget.
bool lfsErrorEstimated(const PipelineParams& params);

// Runs the pipeline synchronously, reusing the stages of PREVIOUS whose inputs match.
// Each completed stage is published through ON_STAGE (may be empty).
std::shared_ptr<const PipelineResult> runPipeline(
    const PipelineParams& params, std::shared_ptr<const PipelineResult> previous, const ProgressCallback& progress,
    const CancelToken* cancel,
    const std::function<void(std::shared_ptr<const PipelineResult>)>& onStage = {});

// The pipeline's first stages on a mesh already in RESULT.mesh, for callers that hold the mesh in
// memory rather than at a path (the Python module): the limit surface of PARAMS' evaluator, and
// the self-intersection check, whose crossings also become a mesh warning.
void buildLimitSurface(PipelineResult& result, const PipelineParams& params, const ProgressCallback& progress,
                       const CancelToken* cancel);
void checkLimitSurfaceSelfIntersections(PipelineResult& result, const CancelToken* cancel);

// The options runPipeline hands the sphere search and the eps-sampling for PARAMS (DIAMETER: the
// limit surface's D), so that a replay of one sphere or one patch (SphereGrowthTrace.h,
// EpsRecursionTrace.h) runs exactly what the pipeline ran.
MedialSphereOptions medialSphereOptions(const PipelineParams& params);
EpsSamplingOptions epsSamplingOptions(const PipelineParams& params, double diameter);

}  // namespace medialoop
