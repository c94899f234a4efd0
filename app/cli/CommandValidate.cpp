#include "CliCommon.h"

namespace medialoop::cli {

void registerValidate(CLI::App& app, const GlobalOptions& g, Commands& cmds) {
    auto* sub = app.add_subcommand("validate", "Check that MESH is a valid control mesh and print its statistics");
    auto mesh = std::make_shared<std::string>();
    sub->add_option("mesh", *mesh, "Control mesh (.obj, .off, .ply, .stl)")->required();
    cmds.add(sub, [=, &g] {
        ValidatedMesh vm = loadMeshOrThrow(*mesh, g);
        nlohmann::json j = controlMeshJson(vm);
        j["mesh"] = *mesh;
        j["valid"] = true;
        j["warnings"] = vm.warnings;
        report(g, "valid control mesh: " + *mesh + "\n" + formatStatistics(vm.stats) +
                      (vm.stats.extraordinaryVertices > 0 ? "extraordinary vertices by valence:\n" + formatExtraordinary(vm.mesh) : ""),
               j);
    });
}

}  // namespace medialoop::cli
