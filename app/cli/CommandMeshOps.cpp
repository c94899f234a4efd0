#include "CliCommon.h"
#include "medialoop/mesh/ControlMeshOps.h"
#include "medialoop/mesh/MeshIO.h"

namespace medialoop::cli {

void registerMeshOps(CLI::App& app, const GlobalOptions& g, Commands& cmds) {
    struct Args { std::string mesh, out; int times = 1; int faces = 480; };
    auto ra = std::make_shared<Args>();
    auto* refine = app.add_subcommand("refine", "Apply Loop subdivision steps to the control mesh (same limit surface)");
    refine->add_option("mesh", ra->mesh, "Control mesh")->required();
    refine->add_option("--times", ra->times, "Number of Loop steps")->check(rangeOf(kRefineTimes))->capture_default_str();
    refine->add_option("-o,--output", ra->out, "Output mesh")->required();
    cmds.add(refine, [=, &g] {
        ValidatedMesh vm = loadMeshOrThrow(ra->mesh, g);
        TriMesh out = loopRefine(vm.mesh, ra->times);
        writeMesh(ra->out, out);
        MeshStatistics s = computeStatistics(out);
        nlohmann::json j = statisticsJson(s);
        j["output"] = ra->out;
        report(g, "wrote " + std::to_string(ra->times) + "x Loop-refined mesh to " + ra->out + "\n" + formatStatistics(s), j);
    });

    auto da = std::make_shared<Args>();
    auto* dec = app.add_subcommand("decimate", "Garland-Heckbert edge-collapse simplification to a control mesh");
    dec->add_option("mesh", da->mesh, "Dense closed manifold mesh")->required();
    dec->add_option("--faces", da->faces, "Target face count")->check(rangeOf(kDecimateFaces))->capture_default_str();
    dec->add_option("-o,--output", da->out, "Output mesh")->required();
    cmds.add(dec, [=, &g] {
        ValidatedMesh vm = loadMeshOrThrow(da->mesh, g);
        TriMesh out = decimate(vm.mesh, da->faces);
        // The result must itself be a valid control mesh; validate before writing.
        PolygonSoup soup{out.points, {}};
        for (const Tri& f : out.faces) soup.polygons.push_back({f[0], f[1], f[2]});
        ValidatedMesh checked = validateControlMesh(soup);
        writeMesh(da->out, checked.mesh);
        nlohmann::json j = statisticsJson(checked.stats);
        j["output"] = da->out;
        report(g, "wrote decimated mesh to " + da->out + "\n" + formatStatistics(checked.stats), j);
    });
}

}  // namespace medialoop::cli
