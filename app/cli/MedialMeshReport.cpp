#include "MedialMeshReport.h"
#include "medialoop/io/MedialMeshIO.h"
#include "medialoop/medial/MedialEnvelope.h"
#include "medialoop/medial/MedialMeshCheck.h"

#include <cstdio>

namespace medialoop::cli {
namespace {
nlohmann::json medialTopologyJson(const MedialMeshTopology& t) {
    return {{"vertices", t.vertices},          {"edges", t.edges},
            {"triangles", t.triangles},        {"tetrahedra", t.tetrahedra},
            {"euler_characteristic", t.eulerCharacteristic}, {"components", t.components},
            {"rim_edges", t.rimEdges},         {"non_manifold_edges", t.nonManifoldEdges},
            {"lone_edges", t.loneEdges}};
}
}  // namespace

void writeMedialMeshFiles(StagedOutputFolder& staged, const std::string& base, const MedialMesh& mesh) {
    writeMedialMeshMa(staged.path(base + ".ma"), mesh);
    writeMedialMeshPly(staged.path(base + ".ply"), mesh);
    writeMedialMeshObj(staged.path(base + ".obj"), mesh);
}

nlohmann::json measureMedialMesh(const MedialMesh& mesh, MedialSide side, const LimitSurface& surface, int sampleLevel,
                                 const char* name, std::string& text) {
    const MedialMeshTopology topology = medialMeshTopology(mesh);
    const long crossings = medialMeshSelfIntersections(mesh, &interruptToken());
    nlohmann::json j = {{"topology", medialTopologyJson(topology)}, {"self_intersections", crossings}};
    char buf[600];
    std::snprintf(buf, sizeof buf,
                  "  %s: %d vertices, %d edges, %d triangles, %d tetrahedra; chi = %d, %d component%s, %d junction edges, "
                  "%ld self-intersections",
                  name, topology.vertices, topology.edges, topology.triangles, topology.tetrahedra,
                  topology.eulerCharacteristic, topology.components, topology.components == 1 ? "" : "s",
                  topology.nonManifoldEdges, crossings);
    text += buf;
    // The outer side's spheres miss the convex parts (unbounded there): no envelope to measure.
    if (side == MedialSide::Inner) {
        const EnvelopeError e = medialEnvelopeError(mesh, surface, sampleLevel, side, &interruptToken());
        j["envelope"] = {{"hausdorff_D", e.hausdorff},
                         {"surface_to_envelope_D", e.surfaceToEnvelope},
                         {"mean_surface_to_envelope_D", e.meanSurfaceToEnvelope},
                         {"envelope_outside_D", e.envelopeOutside},
                         {"surface_samples", e.surfaceSamples},
                         {"sample_level", sampleLevel},
                         {"envelope_balls", e.envelopeBalls}};
        std::snprintf(buf, sizeof buf, "; envelope Hausdorff %.3g D (surface to envelope %.3g, outside %.3g)", e.hausdorff,
                      e.surfaceToEnvelope, e.envelopeOutside);
        text += buf;
    }
    text += "\n";
    return j;
}

}  // namespace medialoop::cli
