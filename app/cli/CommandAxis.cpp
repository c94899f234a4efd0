#include "PipelineOptions.h"
#include "medialoop/mesh/MeshIO.h"
#include "medialoop/io/ResultIO.h"
#include "medialoop/medial/SphereEmptiness.h"
#include "SizeGuard.h"
#include "medialoop/surface/Tessellation.h"
#include "medialoop/base/Geometry.h"
#include "medialoop/base/Parameters.h"

#include <cstdio>
#include <filesystem>

namespace medialoop::cli {

// Each sphere mesh is an icosphere of 162 vertices and 320 faces (~20 kB of OBJ): 10000 of
// them are a 200 MB file, which is as many as a viewer can show anyway.
constexpr IntRange kSphereMeshes{"number of sphere meshes", 0, 10000};

void registerAxis(CLI::App& app, const GlobalOptions& g, Commands& cmds) {
    auto a = std::make_shared<PipelineArgs>();
    auto spheres = std::make_shared<int>(0);
    auto emptinessLevel = std::make_shared<int>(0);
    auto* sub = app.add_subcommand("axis", "Compute the inner and outer medial axis (spheres, MA soups) and write them");
    addPipelineOptions(sub, *a, false);
    sub->add_option("--spheres", *spheres,
                    "Also write sphere meshes for N foot points per side, spread over the bounded spheres (at most " +
                        std::to_string(kSphereMeshes.hi) + ")")
        ->check(rangeOf(kSphereMeshes));
    sub->add_option("--check-emptiness", *emptinessLevel,
                    "Check every bounded sphere against the level-L uniform tessellation of the limit surface: no sample "
                    "inside by more than 50 tau_mesh (summary.json: emptiness_check)")
        ->check(rangeOf(kTessellationLevel));
    cmds.add(sub, [=, &g] {
        a->params.computeSampling = false;
        checkOutDir(a->outDir);
        auto r = runWithProgress(*a, g);
        StagedOutputFolder staged = stageOutDir(a->outDir);
        auto out = [&](const char* name) { return staged.path(name); };
        writeSpheresCsv(out("spheres_inner.csv"), *r->foot, r->spheres->inner);
        writeSpheresCsv(out("spheres_outer.csv"), *r->foot, r->spheres->outer);
        writeSoupObj(out("ma_inner.obj"), r->axis->inner);
        writeSoupObj(out("ma_outer.obj"), r->axis->outer);
        writeSoupMa(out("ma_inner.ma"), r->axis->inner);
        writeSoupMa(out("ma_outer.ma"), r->axis->outer);
        // A side whose spheres are all unbounded (the outside of a convex surface) has no
        // sphere mesh: no file, and the count 0 says why.
        std::string sphereText;
        nlohmann::json sphereMeshes;
        if (*spheres > 0) {
            const int inner = writeSphereMeshes(out("spheres_inner_mesh.obj"), r->spheres->inner, *spheres);
            const int outer = writeSphereMeshes(out("spheres_outer_mesh.obj"), r->spheres->outer, *spheres);
            sphereMeshes = {{"requested", *spheres}, {"inner", inner}, {"outer", outer}};
            auto side = [](const char* name, int n) {
                return n > 0 ? std::to_string(n) + " in spheres_" + name + "_mesh.obj"
                             : std::string("none (no bounded ") + name + " sphere, no file)";
            };
            sphereText = "sphere meshes: inner " + side("inner", inner) + ", outer " + side("outer", outer) + "\n";
        }
        nlohmann::json j = {{"parameters", paramsJson(r->params)},
                            {"control_mesh", controlMeshJson(*r->mesh)},
                            {"foot_points", r->foot->vertices.size()},
                            {"medial_axis", sphereStatsJson(*r)},
                            {"from_cache", r->axisFromCache},
                            {"timings_s", timingsJson(*r)},
                            {"peak_memory_mib", peakMemoryMiB()}};
        if (*spheres > 0) j["sphere_meshes"] = sphereMeshes;
        std::string emptinessText;
        if (*emptinessLevel > 0) {
            checkCountLimit("--check-emptiness", std::to_string(*emptinessLevel), uniformTessellationVertices(double(r->mesh->mesh.points.size()), double(r->mesh->mesh.faces.size()), *emptinessLevel), "samples", a->force);
            const double tol = 50 * tauMesh(1.0, r->params.tolExp);
            ProgressBar bar(!g.quiet);
            const SphereEmptinessReport e = checkSphereEmptiness(*r->surface, *r->spheres, *emptinessLevel, tol, bar.callback());
            bar.done();
            j["emptiness_check"] = {{"dense_level", e.denseLevel},         {"dense_points", e.densePoints},
                                    {"spheres_checked", e.spheresChecked}, {"worst_penetration_D", e.worstPenetration},
                                    {"tolerance_D", e.tolerance},          {"spheres_penetrating", e.penetrating}};
            char buf[200];
            std::snprintf(buf, sizeof buf, "emptiness check at level %d (%ld samples): worst penetration %.3g D, %ld of %ld spheres beyond %.3g D\n",
                          e.denseLevel, e.densePoints, e.worstPenetration, e.penetrating, e.spheresChecked, e.tolerance);
            emptinessText = buf;
        }
        j["lfs_error"] = lfsErrorJson(*r);
        writeSummary(out("summary.json"), j);
        publishOutDir(staged);
        const auto& ms = j["medial_axis"];
        report(g,
               "medial axis of " + a->params.meshPath + " at l=" + std::to_string(a->params.level) + ": " +
                   std::to_string(r->foot->vertices.size()) + " foot points" + (r->axisFromCache ? " (cached)" : "") +
                   "\n  inner: " + ms["inner"]["status"].dump() + ", " + ms["inner"]["triangles"].dump() +
                   " triangles\n  outer: " + ms["outer"]["status"].dump() + ", " + ms["outer"]["triangles"].dump() +
                   " triangles\n" + sphereText + emptinessText + "wrote " + a->outDir + "/{spheres_*.csv, ma_*.obj, ma_*.ma, summary.json}\n",
               j);
    });
}

}  // namespace medialoop::cli
