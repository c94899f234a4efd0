#include "CliCommon.h"
#include "medialoop/surface/Tessellation.h"

#include <chrono>
#include <cstdio>

namespace medialoop::cli {

void registerBench(CLI::App& app, const GlobalOptions& g, Commands& cmds) {
    auto mesh = std::make_shared<std::string>();
    auto* sub = app.add_subcommand("bench", "Print limit-surface evaluation and tessellation speed for MESH");
    sub->add_option("mesh", *mesh, "Control mesh")->required();
    cmds.add(sub, [=, &g] {
        using Clock = std::chrono::steady_clock;
        ValidatedMesh vm = loadMeshOrThrow(*mesh, g);
        auto t0 = Clock::now();
        LimitSurface surface(vm.mesh);
        double build = std::chrono::duration<double>(Clock::now() - t0).count();
        // Single-threaded evaluation rate: position and all five derivatives.
        const int perPatch = 64;
        long evals = 0;
        double sink = 0;
        t0 = Clock::now();
        for (int k = 0; k < surface.numPatches(); ++k)
            for (int i = 0; i < perPatch; ++i) {
                double u = (i % 8 + 0.5) / 9.0, v = (i / 8 + 0.5) / 9.0 * (1 - u);
                sink += surface.evaluate(k, u, v).p.x();
                ++evals;
            }
        double evalTime = std::chrono::duration<double>(Clock::now() - t0).count();
        nlohmann::json j = {{"mesh", *mesh}, {"surface_build_s", build},
                            {"evaluations_per_s", evals / evalTime}, {"checksum", sink}};
        std::string text = "limit surface build: " + std::to_string(build) + " s\n" +
                           "evaluations/s (pos + 5 derivatives, 1 thread): " + std::to_string(evals / evalTime) + "\n";
        for (int level : {4, 8, 16}) {
            t0 = Clock::now();
            Tessellation t = tessellate(surface, level);
            double dt = std::chrono::duration<double>(Clock::now() - t0).count();
            j["tessellation_s"][std::to_string(level)] = dt;
            text += "tessellation l=" + std::to_string(level) + ": " + std::to_string(dt) + " s (" +
                    std::to_string(t.vertices.size()) + " vertices)\n";
        }
        report(g, text, j);
    });
}

}  // namespace medialoop::cli
