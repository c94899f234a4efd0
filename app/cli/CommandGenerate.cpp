#include "CliCommon.h"
#include "medialoop/base/Errors.h"
#include "medialoop/mesh/MeshIO.h"
#include "medialoop/mesh/ShapeGenerators.h"

#include <cmath>

namespace medialoop::cli {

namespace {
void writeGenerated(const GlobalOptions& g, const std::string& what, const TriMesh& m, const std::string& out) {
    // Sizes of inf, NaN or near the largest double make coordinates (or the diagonal) that are
    // not finite: refused before anything is written.
    Vec3 lo = m.points.front(), hi = lo;
    for (const Vec3& p : m.points) {
        if (!p.allFinite()) throw InputError(what + ": a coordinate is not finite (check the sizes given)");
        lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    }
    if (!std::isfinite((hi - lo).norm()) || !((hi - lo).norm() > 0))
        throw InputError(what + ": its bounding-box diagonal is " + formatNumber((hi - lo).norm()) +
                         ": give sizes between 1e-150 and 1e150");
    writeMesh(out, m);
    MeshStatistics s = computeStatistics(m);
    nlohmann::json j = statisticsJson(s);
    j["shape"] = what;
    j["output"] = out;
    report(g, "wrote " + what + " to " + out + "\n" + formatStatistics(s), j);
}
}  // namespace

void registerGenerate(CLI::App& app, const GlobalOptions& g, Commands& cmds) {
    auto* gen = app.add_subcommand("generate", "Write an analytic test shape as a control mesh");
    gen->require_subcommand(1);

    struct TorusArgs { double R = 3, r = 1; int nu = 128, nv = 64; std::string out; };
    auto ta = std::make_shared<TorusArgs>();
    auto* torus = gen->add_subcommand("torus", "Regular torus triangulation, all valences 6 (seed: TORUS128x64)");
    torus->add_option("--R", ta->R, "Main radius")->capture_default_str();
    torus->add_option("--r", ta->r, "Tube radius")->capture_default_str();
    torus->add_option("--nu", ta->nu, "Samples around the main circle")->capture_default_str();
    torus->add_option("--nv", ta->nv, "Samples around the tube")->capture_default_str();
    torus->add_option("-o,--output", ta->out, "Output mesh")->required();
    cmds.add(torus, [=, &g] { writeGenerated(g, "torus", makeTorus(ta->R, ta->r, ta->nu, ta->nv), ta->out); });

    struct CuboidArgs { double sx = 2, sy = 1, sz = 1; std::string out; };
    auto ca = std::make_shared<CuboidArgs>();
    auto* cuboid = gen->add_subcommand("cuboid", "Box of 12 triangles with 6 extraordinary vertices (seed: CUBOID)");
    cuboid->add_option("--sx", ca->sx, "Size along x")->capture_default_str();
    cuboid->add_option("--sy", ca->sy, "Size along y")->capture_default_str();
    cuboid->add_option("--sz", ca->sz, "Size along z")->capture_default_str();
    cuboid->add_option("-o,--output", ca->out, "Output mesh")->required();
    cmds.add(cuboid, [=, &g] { writeGenerated(g, "cuboid", makeCuboid(ca->sx, ca->sy, ca->sz), ca->out); });

    struct IcoArgs { int level = 3; std::string out; };
    auto ia = std::make_shared<IcoArgs>();
    auto* ico = gen->add_subcommand("icosphere", "Subdivided icosahedron with vertices on the unit sphere");
    ico->add_option("--level", ia->level, "Midpoint subdivision steps")->capture_default_str();
    ico->add_option("-o,--output", ia->out, "Output mesh")->required();
    cmds.add(ico, [=, &g] { writeGenerated(g, "icosphere", makeIcosphere(ia->level), ia->out); });
}

}  // namespace medialoop::cli
