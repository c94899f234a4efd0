#include "CliCommon.h"
#include "medialoop/surface/SelfIntersection.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace medialoop::cli {

void registerValidate(CLI::App& app, const GlobalOptions& g, Commands& cmds) {
    auto* sub = app.add_subcommand("validate", "Check that MESH is a valid control mesh and print its statistics");
    auto mesh = std::make_shared<std::string>();
    sub->add_option("mesh", *mesh, "Control mesh (.obj, .off, .ply, .stl)")->required();
    cmds.add(sub, [=, &g] {
        ValidatedMesh vm = loadMeshOrThrow(*mesh, g);
        // A valid control mesh can still have a self-intersecting limit surface (a fold):
        // stated, since the medial axis and lfs of such a surface are not defined.
        const LimitSurface surface(vm.mesh);
        const int level = selfIntersectionCheckLevel(int(vm.mesh.faces.size()));
        const SelfIntersectionReport si = checkSelfIntersections(surface, level, &interruptToken());
        if (si.intersectingPairs > 0) {
            const std::string w = "the limit surface intersects itself: " + std::to_string(si.intersectingPairs) +
                                  " pairs of triangles of its level-" + std::to_string(si.level) +
                                  " tessellation cross (its medial axis and lfs are not defined)";
            vm.warnings.push_back(w);
            if (!g.quiet) std::fprintf(stderr, "medialoop: warning: %s\n", w.c_str());
        }
        nlohmann::json j = controlMeshJson(vm);
        j["mesh"] = *mesh;
        j["valid"] = true;
        j["warnings"] = vm.warnings;
        j["limit_surface"] = {{"self_intersecting", si.intersectingPairs > 0},
                              {"intersecting_triangle_pairs", si.intersectingPairs},
                              {"tessellation_level", si.level},
                              {"tessellation_triangles", si.triangles}};
        report(g, "valid control mesh: " + *mesh + "\n" + formatStatistics(vm.stats) +
                      (vm.stats.extraordinaryVertices > 0 ? "extraordinary vertices by valence:\n" + formatExtraordinary(vm.mesh) : ""),
               j);
    });
}

}  // namespace medialoop::cli
