#include "PipelineOptions.h"
#include "medialoop/io/MedialMeshIO.h"
#include "medialoop/medial/MedialMeshCheck.h"

#include <cstdio>

namespace medialoop::cli {
namespace {
nlohmann::json topologyJson(const MedialMeshTopology& t) {
    return {{"vertices", t.vertices},          {"edges", t.edges},
            {"triangles", t.triangles},        {"tetrahedra", t.tetrahedra},
            {"euler_characteristic", t.eulerCharacteristic}, {"components", t.components},
            {"rim_edges", t.rimEdges},         {"non_manifold_edges", t.nonManifoldEdges},
            {"lone_edges", t.loneEdges}};
}
}  // namespace

void registerMedialMesh(CLI::App& app, const GlobalOptions& g, Commands& cmds) {
    auto a = std::make_shared<PipelineArgs>();
    auto side = std::make_shared<std::string>("inner");
    auto* sub = app.add_subcommand(
        "medial-mesh",
        "Write a clean medial mesh per side (vertices = medial spheres; the dual complex of the union of the "
        "balls): .ma (Q-MAT's layout), .ply with radii, .obj");
    addPipelineOptions(sub, *a, false);
    sub->add_option("--side", *side, "Which medial axis: inner, outer or both")
        ->check(CLI::IsMember({"inner", "outer", "both"}))
        ->capture_default_str();
    cmds.add(sub, [=, &g] {
        a->params.computeSampling = false;
        checkOutDir(a->outDir);
        auto r = runWithProgress(*a, g);
        StagedOutputFolder staged = stageOutDir(a->outDir);
        nlohmann::json sides = nlohmann::json::object();
        std::string text = "medial mesh of " + a->params.meshPath + " at l=" + std::to_string(a->params.level) + " (" +
                           std::to_string(r->foot->vertices.size()) + " foot points)\n";
        for (const char* name : {"inner", "outer"}) {
            if (*side != "both" && *side != name) continue;
            const MedialSide which = std::string(name) == "inner" ? MedialSide::Inner : MedialSide::Outer;
            ProgressBar bar(!g.quiet);
            MedialMeshStatistics stats;
            const MedialMesh mesh = buildMedialMesh(*r->spheres, which, &stats, bar.callback(), &interruptToken());
            const MedialMeshTopology topology = medialMeshTopology(mesh);
            const long crossings = medialMeshSelfIntersections(mesh, &interruptToken());
            bar.done();
            const std::string base = std::string("medial_") + name;
            writeMedialMeshMa(staged.path(base + ".ma"), mesh);
            writeMedialMeshPly(staged.path(base + ".ply"), mesh);
            writeMedialMeshObj(staged.path(base + ".obj"), mesh);
            sides[name] = {{"topology", topologyJson(topology)},
                           {"self_intersections", crossings},
                           {"bounded_spheres", stats.spheres},
                           {"hidden_spheres", stats.hiddenSpheres},
                           {"power_shape", {{"tetrahedra", stats.complexTetrahedra}, {"triangles", stats.complexTriangles}}},
                           {"collapsed", {{"tetrahedra", stats.collapsedTetrahedra}, {"triangles", stats.collapsedTriangles}}}};
            char line[400];
            std::snprintf(line, sizeof line,
                          "  %s: %d vertices, %d edges, %d triangles, %d tetrahedra; chi = %d, %d component%s, "
                          "%d junction edges, %ld self-intersections\n",
                          name, topology.vertices, topology.edges, topology.triangles, topology.tetrahedra,
                          topology.eulerCharacteristic, topology.components, topology.components == 1 ? "" : "s",
                          topology.nonManifoldEdges, crossings);
            text += line;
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
