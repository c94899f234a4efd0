#include "medialoop/pipeline/Pipeline.h"
#include "medialoop/medial/MedialEnvelope.h"
#include "medialoop/medial/MedialMeshPruning.h"
#include "medialoop/medial/MedialMeshSimplification.h"
#include "medialoop/base/Parameters.h"
#include "medialoop/base/Geometry.h"
#include "medialoop/sampling/EpsSampling.h"
#include "medialoop/sampling/EpsSizeEstimate.h"
#include "medialoop/base/Errors.h"
#include "medialoop/medial/MedialAxisCache.h"
#include "medialoop/medial/LfsRefinementCache.h"
#include "medialoop/surface/PatchBvh.h"
#include "medialoop/surface/SingularGrading.h"
#include "medialoop/medial/PointBaselines.h"
#include "medialoop/medial/PowerShape.h"

#include <algorithm>
#include <cstdio>
#include <chrono>
#include <cmath>
#include <optional>

namespace medialoop {
namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

void checkPipelineParams(const PipelineParams& p) {
    checkRange(kFootLevel, p.level);
    checkRange(kSingularRings, p.singularRings);
    checkRange(kStartLevel, p.startLevel);
    checkRange(kTolExp, p.tolExp);
    checkEps(p.eps);
    checkRange(kApproxLevel, p.approxLevelSmooth);
    checkRange(kMedialMeshSpheres, p.medialMeshSpheres);
    if (!(p.medialMeshPruneAngle >= 0 && p.medialMeshPruneAngle < 180))
        throw InputError("the medial mesh's pruning angle must be in [0, 180) degrees, got " + formatNumber(p.medialMeshPruneAngle));
    if (!(p.lfsErrorTarget >= 0 && p.lfsErrorTarget < 1))
        throw InputError("the lfs error target must be in [0, 1), got " + formatNumber(p.lfsErrorTarget));
    if (!(p.nearFocalAccuracy >= 0 && p.nearFocalAccuracy < 1))
        throw InputError("the near-focal accuracy must be in [0, 1), got " + formatNumber(p.nearFocalAccuracy));
}

bool lfsErrorEstimated(const PipelineParams& p) {
    return p.lfsErrorTarget > 0 && p.level >= 2 && p.method == MedialMethod::Smooth;
}

const char* toString(MedialMethod m) {
    switch (m) {
        case MedialMethod::VoronoiPoles: return "poles";
        case MedialMethod::ShrinkingPoints: return "shrinking-points";
        case MedialMethod::PowerShape: return "power-shape";
        default: return "smooth";
    }
}

MedialMethod parseMedialMethod(const std::string& name) {
    for (MedialMethod m : kMedialMethods)
        if (name == toString(m)) return m;
    throw InputError("unknown medial-axis method '" + name + "' (smooth, poles, shrinking-points or power-shape)");
}

MedialSphereOptions medialSphereOptions(const PipelineParams& params) {
    MedialSphereOptions o;
    o.startLevel = params.startLevel;
    o.tolExp = params.tolExp;
    o.search = params.search;
    o.nearFocalAccuracy = params.nearFocalAccuracy;
    return o;
}

EpsSamplingOptions epsSamplingOptions(const PipelineParams& params, double diameter) {
    EpsSamplingOptions o;
    o.eps = params.eps;
    o.criterion = params.criterion;
    o.tolExp = params.tolExp;
    o.singularRadius = params.delta * diameter;
    return o;
}

std::shared_ptr<const PipelineResult> runPipeline(
    const PipelineParams& params, std::shared_ptr<const PipelineResult> prev, const ProgressCallback& progress,
    const CancelToken* cancel, const std::function<void(std::shared_ptr<const PipelineResult>)>& onStage) {
    auto res = std::make_shared<PipelineResult>();
    res->params = params;
    auto publish = [&] {
        if (onStage) onStage(std::make_shared<const PipelineResult>(*res));
    };
    auto timed = [&](const std::string& name, auto&& fn) {
        auto t0 = Clock::now();
        fn();
        res->timings.emplace_back(name, std::chrono::duration<double>(Clock::now() - t0).count());
        publish();
    };
    try {
        checkPipelineParams(params);
        const PipelineParams* pp = prev ? &prev->params : nullptr;
        const bool sameSurface = pp && prev->surface && pp->meshPath == params.meshPath &&
                                 pp->approxLevelSmooth == params.approxLevelSmooth && pp->evaluator == params.evaluator;
        if (sameSurface) {
            res->mesh = prev->mesh;
            res->surface = prev->surface;
            res->selfIntersection = prev->selfIntersection;
        } else {
            timed("load", [&] { res->mesh = std::make_shared<ValidatedMesh>(loadControlMesh(params.meshPath)); });
            timed("limit surface", [&] { buildLimitSurface(*res, params, progress, cancel); });
            timed("self-intersection", [&] { checkLimitSurfaceSelfIntersections(*res, cancel); });
        }
        if (params.displayLevel > 0) {
            if (sameSurface && prev->display && pp->displayLevel == params.displayLevel) res->display = prev->display;
            else res->display = std::make_shared<Tessellation>(tessellate(*res->surface, params.displayLevel, {}, cancel));
            if (prev && prev->display == res->display && prev->displayCurvature) res->displayCurvature = prev->displayCurvature;
            else res->displayCurvature = std::make_shared<const std::vector<SurfaceCurvature>>(tessellationCurvature(*res->display));
        }
        try {
            checkTessellationSize("--level", res->mesh->mesh, params.level, double(params.maxFootPoints), "foot points");
        } catch (const InputError&) {
            res->sizeLimitReached = true;
            throw;
        }
        const bool sameFoot = sameSurface && prev->foot && pp->level == params.level &&
                              pp->singularRings == params.singularRings;
        if (sameFoot) res->foot = prev->foot;
        else timed("tessellation", [&] {
            res->foot = std::make_shared<Tessellation>(gradeTowardSingularVertices(
                *res->surface, tessellate(*res->surface, params.level, progress, cancel), params.singularRings, cancel));
        });
        if (!params.computeAxis) {
            res->finished = true;
            publish();
            return res;
        }
        const bool sameAxis = sameFoot && prev->spheres &&
                              pp->startLevel == params.startLevel && pp->tolExp == params.tolExp &&
                              pp->search == params.search && pp->method == params.method &&
                              pp->nearFocalAccuracy == params.nearFocalAccuracy &&
                              pp->lfsErrorTarget == params.lfsErrorTarget;
        if (sameSurface && prev->bvh && pp->startLevel == params.startLevel) res->bvh = prev->bvh;
        if (sameAxis) {
            res->spheres = prev->spheres;
            res->axis = prev->axis;
            res->lfs = prev->lfs;
            res->lfsRefinement = prev->lfsRefinement;
            res->axisFromCache = prev->axisFromCache;
        } else {
            MedialAxisKey key{hashMesh(res->mesh->mesh), params.level, params.startLevel, params.tolExp,
                              params.approxLevelSmooth, params.search, params.evaluator, params.singularRings,
                              int(params.method), params.nearFocalAccuracy};
            const std::string dir = params.cacheDir.empty() ? defaultCacheDir() : params.cacheDir;
            // The baselines take seconds where the smooth method takes minutes: never cached.
            const bool cacheable = params.useCache && params.method == MedialMethod::Smooth;
            if (params.method != MedialMethod::Smooth) {
                timed("medial spheres", [&] {
                    const double D = res->surface->diameter();
                    MedialSpheres s = params.method != MedialMethod::ShrinkingPoints
                                          ? voronoiPoles(*res->foot, D, progress, cancel)
                                          : shrinkingBallOnPoints(*res->foot, D, tauMesh(D, params.tolExp), progress, cancel);
                    s.tauMesh = tauMesh(D, params.tolExp);
                    res->spheres = std::make_shared<MedialSpheres>(std::move(s));
                });
            }
            if (cacheable && !res->spheres) {
                auto cached = loadCachedSpheres(dir, key, res->foot->vertices.size());
                if (cached && plausibleSpheres(*cached, *res->foot, *res->surface)) {
                    res->spheres = std::make_shared<MedialSpheres>(std::move(*cached));
                    res->axisFromCache = true;
                }
            }
            if (!res->spheres) {
                if (!res->bvh)
                    timed("patch bvh", [&] { res->bvh = std::make_shared<PatchBvh>(*res->surface, params.startLevel, progress, cancel); });
                timed("medial spheres", [&] {
                    res->spheres = std::make_shared<MedialSpheres>(computeMedialSpheres(
                        *res->surface, *res->bvh, *res->foot, medialSphereOptions(params), progress, cancel));
                });
                if (cacheable) storeCachedSpheres(dir, key, *res->spheres);
            }
            if (params.method == MedialMethod::PowerShape)
                timed("ma soups", [&] {
                    res->axis = std::make_shared<MedialAxis>(powerShape(*res->spheres, nullptr, progress, cancel));
                });
            else
                timed("ma soups", [&] { res->axis = std::make_shared<MedialAxis>(buildMedialAxis(*res->foot, *res->spheres)); });
            if (lfsErrorEstimated(params)) {
                LfsRefinementOptions o;
                o.target = params.lfsErrorTarget;
                o.spheres = medialSphereOptions(params);
                std::optional<RefinedAxis> cached;
                if (cacheable)
                    cached = loadCachedRefinement(dir, key, o, *res->axis, res->surface->numPatches(), res->surface->diameter());
                if (cached) {
                    res->axis = std::make_shared<MedialAxis>(std::move(cached->axis));
                    res->lfsRefinement = std::make_shared<const LfsRefinement>(std::move(cached->refinement));
                } else {
                    if (!res->bvh)
                        timed("patch bvh", [&] { res->bvh = std::make_shared<PatchBvh>(*res->surface, params.startLevel, progress, cancel); });
                    timed("lfs refinement", [&] {
                        RefinedAxis refined{*res->axis, {}};
                        refined.refinement =
                            refineLfs(*res->surface, *res->bvh, *res->foot, *res->spheres, refined.axis, o, progress, cancel);
                        if (cacheable) storeCachedRefinement(dir, key, o, refined);
                        res->axis = std::make_shared<MedialAxis>(std::move(refined.axis));
                        res->lfsRefinement = std::make_shared<const LfsRefinement>(std::move(refined.refinement));
                    });
                }
            }
            if (params.needPatchBvh && !res->bvh)
                timed("patch bvh", [&] { res->bvh = std::make_shared<PatchBvh>(*res->surface, params.startLevel, progress, cancel); });
            const double margin = res->lfsRefinement ? 1 + res->lfsRefinement->eta : 1.0;
            timed("lfs oracle", [&] { res->lfs = std::make_shared<LfsOracle>(*res->axis, margin); });
        }
        if (params.computeMedialMesh && res->spheres) {
            if (prev && prev->medialMeshInner && prev->spheres == res->spheres && pp->medialMeshPruneAngle == params.medialMeshPruneAngle) {
                res->medialMeshInner = prev->medialMeshInner;
                res->medialMeshOuter = prev->medialMeshOuter;
            } else {
                timed("medial mesh", [&] {
                    for (const MedialSide side : {MedialSide::Inner, MedialSide::Outer})
                        (side == MedialSide::Inner ? res->medialMeshInner : res->medialMeshOuter) =
                            std::make_shared<const MedialMesh>(buildPrunedMedialMesh(
                                *res->foot, *res->spheres, side, params.medialMeshPruneAngle, nullptr, nullptr, progress, cancel));
                });
            }
            if (params.medialMeshSpheres > 0) {
                if (prev && prev->medialMeshSimplified && prev->medialMeshInner == res->medialMeshInner &&
                    pp->medialMeshSpheres == params.medialMeshSpheres) {
                    res->medialMeshSimplified = prev->medialMeshSimplified;
                    res->medialEnvelope = prev->medialEnvelope;
                } else {
                    timed("medial mesh simplification", [&] {
                        MedialSimplificationOptions o;
                        o.targetVertices = params.medialMeshSpheres;
                        res->medialMeshSimplified = std::make_shared<const MedialMesh>(
                            simplifyMedialMesh(*res->medialMeshInner, o, nullptr, cancel));
                        res->medialEnvelope = std::make_shared<const TriMesh>(medialEnvelopeMesh(*res->medialMeshSimplified));
                    });
                }
            }
        }
        if (res->display) {
            if (prev && prev->displayLfs && prev->display == res->display && prev->lfs == res->lfs) {
                res->displayLfs = prev->displayLfs;
                res->displayLfsSide = prev->displayLfsSide;
            } else {
                std::vector<Vec3> q;
                q.reserve(res->display->vertices.size());
                for (const auto& v : res->display->vertices) q.push_back(v.geom.p);
                // The nearer soup comes with the same two distance queries as lfs, at no cost.
                auto side = std::make_shared<std::vector<LfsSide>>();
                res->displayLfs = std::make_shared<const std::vector<double>>(res->lfs->lfs(q, *side));
                res->displayLfsSide = std::move(side);
                publish();
            }
        }
        const bool sameEpsParams =
            sameAxis && pp->eps == params.eps && pp->delta == params.delta && pp->criterion == params.criterion;
        const bool sameEps = sameEpsParams && prev->eps, sameRates = sameEpsParams && prev->rates;
        // The size estimate, computed at most once and only when a stage below runs anew.
        std::optional<double> epsEstimate;
        auto estimate = [&] {
            if (!epsEstimate)
                epsEstimate = estimateEpsTriangles(*res->surface, *res->lfs,
                                                   epsSamplingOptions(params, res->surface->diameter()), cancel);
            return *epsEstimate;
        };
        if (((params.computeSampling && !sameEps) || (params.computeRates && !sameRates)) && params.maxEpsTriangles > 0 &&
            estimate() > params.maxEpsTriangles) {
            char msg[160];
            std::snprintf(msg, sizeof msg, "eps %g would need ~%.2g triangles (limit %.2g)", params.eps, estimate(),
                          params.maxEpsTriangles);
            res->sizeLimitReached = true;
            throw InputError(msg);
        }
        if (params.computeSampling) {
            if (sameEps) res->eps = prev->eps;
            else {
                timed("eps sampling", [&] {
                    EpsSamplingOptions o = epsSamplingOptions(params, res->surface->diameter());
                    o.maxSubTriangles = params.epsSubTriangleLimit == PipelineParams::kEpsLimitFromEstimate
                                            ? epsSubTriangleBudget(estimate())
                                            : std::max(params.epsSubTriangleLimit, 0L);
                    res->eps = std::make_shared<EpsSampling>(
                        computeEpsSampling(*res->surface, *res->lfs, o, progress, cancel));
                });
            }
        }
        if (params.computeRates) {
            if (sameRates) res->rates = prev->rates;
            else {
                timed("tessellation rates", [&] {
                    TessellationRateOptions o;
                    o.eps = params.eps;
                    o.tolExp = params.tolExp;
                    o.singularRadius = params.delta * res->surface->diameter();
                    o.criterion = params.criterion;
                    res->rates = std::make_shared<TessellationRates>(
                        computeTessellationRates(*res->surface, *res->lfs, o, progress, cancel));
                });
            }
        }
    } catch (const Cancelled& e) {
        res->cancelled = true;
        res->error = e.what();
    } catch (const EpsSamplingTooLarge& e) {
        res->epsLimitReached = true;
        res->error = e.what();
    } catch (const InputError& e) {
        res->error = e.what();
    } catch (const std::exception& e) {
        res->error = std::string("internal error: ") + e.what();
    }
    res->finished = true;
    publish();
    return res;
}

void buildLimitSurface(PipelineResult& result, const PipelineParams& params, const ProgressCallback& progress,
                       const CancelToken* cancel) {
    LimitSurface::Options o;
    o.approxLevelSmooth = params.approxLevelSmooth;
    o.evaluator = params.evaluator;
    result.surface = std::make_shared<LimitSurface>(result.mesh->mesh, o, progress, cancel);
}

void checkLimitSurfaceSelfIntersections(PipelineResult& result, const CancelToken* cancel) {
    const int level = selfIntersectionCheckLevel(int(result.mesh->mesh.faces.size()));
    auto report = std::make_shared<SelfIntersectionReport>(checkSelfIntersections(*result.surface, level, cancel));
    if (report->intersectingPairs > 0) {
        auto mesh = std::make_shared<ValidatedMesh>(*result.mesh);
        mesh->warnings.push_back("the limit surface intersects itself: " + std::to_string(report->intersectingPairs) +
                                 " pairs of triangles of its level-" + std::to_string(report->level) +
                                 " tessellation cross (its medial axis and lfs are not defined)");
        result.mesh = std::move(mesh);
    }
    result.selfIntersection = std::move(report);
}

}  // namespace medialoop
