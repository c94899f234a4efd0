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
        nlohmann::json j = {{"mesh", *mesh}};
        std::string text;
        // Both evaluators on the same patches and parameters: Bfr (Gregory end caps) and exact Loop.
        for (auto kind : {LimitSurface::Evaluator::Bfr, LimitSurface::Evaluator::Exact}) {
            const std::string name = LimitSurface::toString(kind);
            LimitSurface::Options o;
            o.evaluator = kind;
            auto t0 = Clock::now();
            LimitSurface surface(vm.mesh, o);
            const double build = std::chrono::duration<double>(Clock::now() - t0).count();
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
            const double evalTime = std::chrono::duration<double>(Clock::now() - t0).count();
            nlohmann::json& e = j[name];
            e = {{"surface_build_s", build}, {"evaluations_per_s", evals / evalTime}, {"checksum", sink}};
            text += name + ": limit surface build " + std::to_string(build) + " s, evaluations/s (pos + 5 derivatives, 1 thread) " +
                    std::to_string(evals / evalTime) + "\n";
            for (int level : {4, 8, 16}) {
                t0 = Clock::now();
                Tessellation t = tessellate(surface, level);
                const double dt = std::chrono::duration<double>(Clock::now() - t0).count();
                e["tessellation_s"][std::to_string(level)] = dt;
                text += name + ": tessellation l=" + std::to_string(level) + " " + std::to_string(dt) + " s (" +
                        std::to_string(t.vertices.size()) + " vertices)\n";
            }
        }
        report(g, text, j);
    });
}

}  // namespace medialoop::cli
