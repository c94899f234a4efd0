#include "PipelineOptions.h"
#include "MedialMeshReport.h"
#include "medialoop/medial/MedialMeshPruning.h"
#include "medialoop/medial/MedialMeshSimplification.h"
#include "SizeGuard.h"
#include "medialoop/surface/Tessellation.h"

#include "medialoop/base/OutputFolder.h"

#include <cstdio>

namespace medialoop::cli {

void registerMedialMesh(CLI::App& app, const GlobalOptions& g, Commands& cmds) {
    auto a = std::make_shared<PipelineArgs>();
    auto side = std::make_shared<std::string>("inner");
    auto envelopeLevel = std::make_shared<int>(0);
    auto target = std::make_shared<int>(0);
    auto prune = std::make_shared<double>(PipelineParams{}.medialMeshPruneAngle);
    auto* sub = app.add_subcommand(
        "medial-mesh",
        "Write a clean medial mesh per side (vertices = medial spheres; the dual complex of the union of the "
        "balls): .ma (Q-MAT's layout), .ply with radii, .obj");
    addPipelineOptions(sub, *a, false);
    sub->add_option("--side", *side, "Which medial axis: inner, outer or both")
        ->check(CLI::IsMember({"inner", "outer", "both"}))
        ->capture_default_str();
    sub->add_option("--envelope-level", *envelopeLevel,
                    "Tessellation level of the surface samples the inner envelope's Hausdorff error is measured on "
                    "(0: 2 l, at least 8)")
        ->check(rangeOf(kTessellationLevel));
    sub->add_option("--spheres", *target,
                    "Also a simplified medial mesh of N spheres per side (Q-MAT's sphere quadric error, topology kept): "
                    "medial_SIDE_simplified.{ma,ply,obj}")
        ->check(rangeOf(kMedialMeshSpheres));
    sub->add_option("--prune", *prune,
                    "Prune what only spheres seeing their two touch points under less than this many degrees span (spikes "
                    "towards curvature ridges, fins at the sheets' rims; homotopy kept); 0: the full complex")
        ->check(CLI::Range(0.0, 179.0))
        ->capture_default_str();
    cmds.add(sub, [=, &g] {
        a->params.computeSampling = false;
        checkOutDir(a->outDir);
        const int sampleLevel = *envelopeLevel > 0 ? *envelopeLevel : std::clamp(2 * a->params.level, 8, 64);
        auto r = runWithProgress(*a, g);
        checkCountLimit("--envelope-level", std::to_string(sampleLevel),
                        uniformTessellationVertices(double(r->mesh->mesh.points.size()), double(r->mesh->mesh.faces.size()), sampleLevel),
                        "samples", a->force);
        StagedOutputFolder staged = stageOutDir(a->outDir);
        nlohmann::json sides = nlohmann::json::object();
        std::string text = "medial mesh of " + a->params.meshPath + " at l=" + std::to_string(a->params.level) + " (" +
                           std::to_string(r->foot->vertices.size()) + " foot points)\n";
        for (const char* name : {"inner", "outer"}) {
            if (*side != "both" && *side != name) continue;
            const MedialSide which = std::string(name) == "inner" ? MedialSide::Inner : MedialSide::Outer;
            ProgressBar bar(!g.quiet);
            MedialMeshStatistics stats;
            MedialPruningStatistics pruned;
            const MedialMesh mesh = buildPrunedMedialMesh(*r->foot, *r->spheres, which, *prune, &stats, &pruned,
                                                          bar.callback(), &interruptToken());
            const std::string base = std::string("medial_") + name;
            nlohmann::json& out = sides[name];
            out = measureMedialMesh(mesh, which, *r->surface, sampleLevel, name, text);
            out["bounded_spheres"] = stats.spheres;
            out["hidden_spheres"] = stats.hiddenSpheres;
            out["power_shape"] = {{"tetrahedra", stats.complexTetrahedra}, {"triangles", stats.complexTriangles}};
            out["collapsed"] = {{"tetrahedra", stats.collapsedTetrahedra}, {"triangles", stats.collapsedTriangles}};
            out["pruned"] = {{"angle_deg", *prune},
                             {"triangles", pruned.triangles},
                             {"edges", pruned.edges},
                             {"vertices", pruned.vertices}};
            writeMedialMeshFiles(staged, base, mesh);
            if (*target > 0) {
                MedialSimplificationOptions o;
                o.targetVertices = *target;
                MedialSimplificationStatistics ss;
                const MedialMesh simple = simplifyMedialMesh(mesh, o, &ss, &interruptToken());
                nlohmann::json& so = out["simplified"];
                so = measureMedialMesh(simple, which, *r->surface, sampleLevel, (std::string(name) + " simplified").c_str(), text);
                so["target_vertices"] = *target;
                so["reached_target"] = ss.reachedTarget;
                so["contractions"] = ss.contractions;
                writeMedialMeshFiles(staged, base + "_simplified", simple);
            }
            bar.done();
        }
        nlohmann::json j = {{"parameters", paramsJson(r->params)},
                            {"control_mesh", controlMeshJson(*r->mesh)},
                            {"foot_points", r->foot->vertices.size()},
                            {"medial_mesh", sides},
                            {"from_cache", r->axisFromCache},
                            {"timings_s", timingsJson(*r)},
                            {"peak_memory_mib", peakMemoryMiB()}};
        writeSummary(staged.path("summary.json"), j);
        publishOutDir(staged);
        report(g, text + "wrote " + a->outDir + "/{medial_*.ma, medial_*.ply, medial_*.obj, summary.json}\n", j);
    });
}

}  // namespace medialoop::cli
