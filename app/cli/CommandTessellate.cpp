#include "CliCommon.h"
#include "medialoop/base/Errors.h"
#include "medialoop/mesh/MeshIO.h"
#include "SizeGuard.h"
#include "medialoop/surface/Tessellation.h"

namespace medialoop::cli {

void registerTessellate(CLI::App& app, const GlobalOptions& g, Commands& cmds) {
    struct Args { std::string mesh, out, evaluator = "bfr"; int level = 4; int approx = 6; bool force = false; };
    auto a = std::make_shared<Args>();
    auto* sub = app.add_subcommand("tessellate", "Uniformly tessellate the Loop limit surface at level l");
    sub->add_option("mesh", a->mesh, "Control mesh")->required();
    sub->add_option("-l,--level", a->level, "Tessellation level l (segments per control edge)")
        ->check(rangeOf(kTessellationLevel))
        ->capture_default_str();
    sub->add_option("--approx-level", a->approx, "Bfr smooth approximation level (Gregory end-cap depth)")
        ->check(rangeOf(kApproxLevel))
        ->capture_default_str();
    addEvaluatorOption(sub, a->evaluator);
    sub->add_option("-o,--output", a->out, "Output OBJ with normals")->required();
    sub->add_flag("--force", a->force, "Tessellate even above the size limit (2e6 vertices)");
    cmds.add(sub, [=, &g] {
        ValidatedMesh vm = loadMeshOrThrow(a->mesh, g);
        checkCountLimit("--level", std::to_string(a->level), uniformTessellationVertices(double(vm.mesh.points.size()), double(vm.mesh.faces.size()), a->level), "vertices", a->force);
        ProgressBar bar(!g.quiet);
        LimitSurface::Options opts;
        opts.approxLevelSmooth = a->approx;
        opts.evaluator = LimitSurface::parseEvaluator(a->evaluator);
        LimitSurface surface(vm.mesh, opts, bar.callback());
        Tessellation t = tessellate(surface, a->level, bar.callback());
        bar.done();
        std::vector<Vec3> normals = t.normals();
        ObjWriteOptions w;
        w.normals = &normals;
        w.header = "medialoop tessellation of " + a->mesh + " at level " + std::to_string(a->level);
        writeObj(a->out, t.mesh(), w);
        nlohmann::json j = {{"mesh", a->mesh}, {"level", a->level}, {"evaluator", a->evaluator}, {"vertices", t.vertices.size()},
                            {"triangles", t.triangles.size()}, {"output", a->out}};
        report(g, "wrote level-" + std::to_string(a->level) + " tessellation (" + std::to_string(t.vertices.size()) +
                      " vertices, " + std::to_string(t.triangles.size()) + " triangles) to " + a->out + "\n", j);
    });
}

}  // namespace medialoop::cli
