// medialoop study torus [--u 128 --v 64 --R 3 --r 1] --out DIR: the seed's TORUS128x64
// (ch. 5.2.3). The limit surface's x-z cross-section, sampled where N rays from the tube
// centre (R, 0, 0) cross it, against the analytic torus (Fig. 5.9; signed, negative inside)
// and against the leading-order Loop offset (medial/TorusStudy.h); and the x-z section of the
// inner MA of each method against the analytic circle of radius R (Fig. 5.11), with the
// seed's SAMPLING2D baseline: inscribed circles of the section polyline (ShrinkingCircle2d.h).
#include "PipelineOptions.h"
#include "PlotScript.h"
#include "StudyLists.h"
#include "medialoop/base/AtomicFile.h"
#include "medialoop/base/Errors.h"
#include "medialoop/base/Geometry.h"
#include "medialoop/medial/PointBaselines.h"
#include "medialoop/medial/PowerShape.h"
#include "medialoop/medial/ShrinkingCircle2d.h"
#include "medialoop/medial/TorusStudy.h"
#include "medialoop/mesh/ShapeGenerators.h"
#include "medialoop/surface/PatchBvh.h"
#include "SizeGuard.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#ifndef MEDIALOOP_TORUS_PLOT_SCRIPT
#define MEDIALOOP_TORUS_PLOT_SCRIPT "scripts/plot_torus.py"
#endif

namespace medialoop::cli {
namespace {

struct TorusArgs {
    std::string outDir;
    int nu = 128, nv = 64;
    double R = 3, r = 1;
    int level = 2;
    int samples = 1024;
    int startLevel = 16;
    int tolExp = 6;
    std::string methods = "smooth,poles,shrinking-points";
    bool force = false;
    bool noPlots = false;
};

struct SectionStats {
    std::size_t points = 0;
    double maxToCircle = 0, meanToCircle = 0, maxToSegment = 0;
    double xMin = 0, xMax = 0, zMin = 0, zMax = 0;
};

void runTorus(const TorusArgs& a, const GlobalOptions& g) {
    using Clock = std::chrono::steady_clock;
    const std::vector<MedialMethod> methods = parseMethodList(a.methods);
    if (!(a.R > a.r && a.r > 0)) throw InputError("--R and --r: need R > r > 0");
    if (a.nu < 8 || a.nv < 8) throw InputError("--u and --v must be at least 8");
    const double faces = 2.0 * a.nu * a.nv;
    checkCountLimit("--level", std::to_string(a.level), faces * a.level * a.level / 2, "foot points", a.force);
    checkOutDir(a.outDir);
    const auto t0 = Clock::now();
    const TriMesh mesh = makeTorus(a.R, a.r, a.nu, a.nv);
    ProgressBar bar(!g.quiet);
    const LimitSurface surface(mesh, LimitSurface::Options{}, bar.callback(), &interruptToken());
    const PatchBvh bvh(surface, a.startLevel, bar.callback(), &interruptToken());
    const double D = surface.diameter();
    const Vec3 centre(a.R, 0, 0);

    // Fig. 5.9: the cross-section samples of the limit surface against the torus.
    const std::vector<Vec3> section =
        raySection(bvh, centre, Vec3::UnitX(), Vec3::UnitZ(), a.samples, a.r, 1e-12 * D, &interruptToken());
    std::ostringstream scsv;
    scsv.precision(12);
    scsv << "k,angle_deg,x,z,distance,predicted\n";
    double dMin = 1e300, dMax = -1e300, dMean = 0, predMin = 1e300, predMax = -1e300, worstVsPred = 0;
    for (int k = 0; k < a.samples; ++k) {
        const Vec3& p = section[std::size_t(k)];
        const double v = std::atan2(p.z(), p.x() - a.R);
        const double d = torusSignedDistance(p, a.R, a.r), pred = loopTorusOffset(a.R, a.r, a.nu, a.nv, v);
        dMin = std::min(dMin, d), dMax = std::max(dMax, d), dMean += d / a.samples;
        predMin = std::min(predMin, pred), predMax = std::max(predMax, pred);
        worstVsPred = std::max(worstVsPred, std::abs(d - pred));
        scsv << k << ',' << 360.0 * k / a.samples << ',' << p.x() << ',' << p.z() << ',' << d << ',' << pred << '\n';
    }

    // Fig. 5.11: the inner MA's x-z section near (R, 0, 0), per method and the 2D baseline.
    const TorusMedialSegment seg = loopTorusMedialSegment(a.R, a.r, a.nu, a.nv);
    Plane plane;
    plane.normal = Vec3::UnitY();
    plane.offset = 0;
    std::ostringstream mcsv;
    mcsv.precision(12);
    mcsv << "method,x,z,distance_to_circle,distance_to_predicted\n";
    nlohmann::json methodRows = nlohmann::json::array();
    std::ostringstream text;
    text.precision(4);
    auto addSection = [&](const std::string& name, const std::vector<Vec2>& xz, double seconds, std::size_t footPoints) {
        SectionStats s;
        s.xMin = s.zMin = 1e300, s.xMax = s.zMax = -1e300;
        for (const Vec2& q : xz) {
            const double dc = std::hypot(q.x() - a.R, q.y()), ds = distanceToSegment(seg, a.R, q.x(), q.y());
            s.maxToCircle = std::max(s.maxToCircle, dc);
            s.meanToCircle += dc / double(xz.size());
            s.maxToSegment = std::max(s.maxToSegment, ds);
            s.xMin = std::min(s.xMin, q.x()), s.xMax = std::max(s.xMax, q.x());
            s.zMin = std::min(s.zMin, q.y()), s.zMax = std::max(s.zMax, q.y());
            mcsv << name << ',' << q.x() << ',' << q.y() << ',' << dc << ',' << ds << '\n';
        }
        s.points = xz.size();
        methodRows.push_back({{"method", name},
                              {"foot_points", footPoints},
                              {"section_points", s.points},
                              {"max_distance_to_circle", s.maxToCircle},
                              {"mean_distance_to_circle", s.meanToCircle},
                              {"max_distance_to_predicted_segment", s.maxToSegment},
                              {"x_range", {s.xMin, s.xMax}},
                              {"z_range", {s.zMin, s.zMax}},
                              {"seconds", seconds}});
        text << "  " << name << ": " << s.points << " section points, to the circle max " << s.maxToCircle << " mean "
             << s.meanToCircle << ", to the predicted segment max " << s.maxToSegment << ", x in [" << s.xMin << ", "
             << s.xMax << "], z in [" << s.zMin << ", " << s.zMax << "]  (" << seconds << " s)\n";
    };
    const Tessellation foot = tessellate(surface, a.level, bar.callback(), &interruptToken());
    std::ostringstream pcsv;
    pcsv.precision(12);
    pcsv << "method,foot_angle_deg,rho,z,radius,status,distance_to_circle,distance_to_predicted\n";
    for (MedialMethod m : methods) {
        const auto ts = Clock::now();
        MedialSpheres spheres;
        if (m == MedialMethod::Smooth) {
            MedialSphereOptions o;
            o.startLevel = a.startLevel;
            o.tolExp = a.tolExp;
            spheres = computeMedialSpheres(surface, bvh, foot, o, bar.callback(), &interruptToken());
        } else if (m == MedialMethod::VoronoiPoles || m == MedialMethod::PowerShape) {
            spheres = voronoiPoles(foot, D, bar.callback(), &interruptToken());
        } else {
            spheres = shrinkingBallOnPoints(foot, D, tauMesh(D, a.tolExp), bar.callback(), &interruptToken());
        }
        const MedialAxis axis = m == MedialMethod::PowerShape ? powerShape(spheres, nullptr, bar.callback(), &interruptToken())
                                                              : buildMedialAxis(foot, spheres);
        std::vector<Vec2> xz;
        for (const Vec3& p : soupSection(axis.inner, plane))
            if (p.x() > 0) xz.emplace_back(p.x(), p.z());
        addSection(toString(m), xz, std::chrono::duration<double>(Clock::now() - ts).count(), foot.vertices.size());
        // Every inner medial point in its own meridian half-plane (rho = |(x, y)|, z): against the
        // predicted segment by status, over all foot points; the ones within one control column
        // of the section (|angle about z| <= 2 pi / u) go to torus_ma_points.csv.
        nlohmann::json byStatus = nlohmann::json::object();
        for (std::size_t i = 0; i < foot.vertices.size(); ++i) {
            const Vec3& f = foot.vertices[i].geom.p;
            const MedialSphere& s = spheres.inner[i];
            const double rho = std::hypot(s.centre.x(), s.centre.y());
            const double ds = distanceToSegment(seg, a.R, rho, s.centre.z());
            const std::string st = toString(s.status);
            if (!byStatus.contains(st)) byStatus[st] = {{"count", 0}, {"max_distance_to_predicted_segment", 0.0}};
            nlohmann::json& b = byStatus[st];
            b["count"] = b.value("count", 0) + 1;
            b["max_distance_to_predicted_segment"] = std::max(b.value("max_distance_to_predicted_segment", 0.0), ds);
            if (f.x() > 0 && std::abs(std::atan2(f.y(), f.x())) <= 2 * M_PI / a.nu)
                pcsv << toString(m) << ',' << std::atan2(f.z(), std::hypot(f.x(), f.y()) - a.R) * 180 / M_PI << ','
                     << rho << ',' << s.centre.z() << ',' << s.radius << ',' << st << ','
                     << std::hypot(rho - a.R, s.centre.z()) << ',' << ds << '\n';
        }
        methodRows.back()["meridian_medial_points_by_status"] = byStatus;
    }
    {
        const auto ts = Clock::now();
        std::vector<Vec2> polygon, xz;
        for (const Vec3& p : section) polygon.emplace_back(p.x(), p.z());
        for (const MedialCircle2d& c : shrinkingCircles2d(polygon, 1e-12 * D)) xz.push_back(c.centre);
        addSection("sampling2d", xz, std::chrono::duration<double>(Clock::now() - ts).count(), polygon.size());
    }
    bar.done();

    StagedOutputFolder staged = stageOutDir(a.outDir);
    writeTextFile(staged.path("torus_section.csv"), scsv.str());
    writeTextFile(staged.path("torus_ma_section.csv"), mcsv.str());
    writeTextFile(staged.path("torus_ma_points.csv"), pcsv.str());
    nlohmann::json j = {
        {"parameters",
         {{"u", a.nu}, {"v", a.nv}, {"R", a.R}, {"r", a.r}, {"faces", mesh.faces.size()}, {"level", a.level},
          {"samples", a.samples}, {"start_level", a.startLevel}, {"tol_exp", a.tolExp}}},
        {"diameter", D},
        {"units", "model units (the torus of R, r); divide by diameter for D"},
        {"surface_section",
         {{"samples", a.samples},
          {"distance_min", dMin},
          {"distance_max", dMax},
          {"distance_mean", dMean},
          {"all_inside", dMax < 0},
          {"predicted_min", predMin},
          {"predicted_max", predMax},
          {"max_deviation_from_prediction", worstVsPred},
          {"prediction", "-(h_u^2 (R + r cos v) cos v + h_v^2 r) / 6, h = 2 pi / n (medial/TorusStudy.h)"}}},
        {"predicted_ma_segment",
         {{"x", a.R + seg.shift}, {"z_half_length", seg.halfLength}, {"shift", seg.shift}}},
        {"ma_section", methodRows},
        {"seconds", std::chrono::duration<double>(Clock::now() - t0).count()},
        {"plots", false}};
    // The plot script reads summary.json (R, the predicted segment): write it first.
    writeSummary(staged.path("summary.json"), j);
    std::string why;
    const bool plotted =
        !a.noPlots && runPlotScript(MEDIALOOP_TORUS_PLOT_SCRIPT, "MEDIALOOP_TORUS_PLOT_SCRIPT", staged.staging(), why);
    if (!a.noPlots && !plotted && !g.quiet) std::fprintf(stderr, "medialoop: warning: plot skipped: %s\n", why.c_str());
    j["plots"] = plotted;
    writeSummary(staged.path("summary.json"), j);
    publishOutDir(staged);
    std::ostringstream head;
    head.precision(4);
    head << "torus " << a.nu << "x" << a.nv << " (R " << a.R << ", r " << a.r << "): " << a.samples
         << " section samples, distance to the torus in [" << dMin << ", " << dMax << "] (predicted [" << predMin
         << ", " << predMax << "], worst deviation " << worstVsPred << ")\n"
         << "inner MA x-z section vs the circle (predicted segment x = " << a.R + seg.shift << ", |z| <= "
         << seg.halfLength << "):\n";
    report(g,
           head.str() + text.str() + "wrote " + a.outDir + "/{torus_section.csv, torus_ma_section.csv, torus_ma_points.csv, summary.json" +
               (plotted ? ", torus_section.png, torus_ma_section.png" : "") + "}\n",
           j);
}

}  // namespace

void registerStudyTorus(CLI::App* study, const GlobalOptions& g, Commands& cmds) {
    auto a = std::make_shared<TorusArgs>();
    auto* sub = study->add_subcommand(
        "torus", "The seed's TORUS128x64: the limit surface's x-z section against the analytic torus (Fig. 5.9) and "
                 "the inner MA's section against the circle of radius R for each method and a 2D baseline (Fig. 5.11)");
    sub->add_option("-o,--out", a->outDir, "Output folder")->required();
    sub->add_option("--u", a->nu, "Samples around the z axis")->check(CLI::Range(8, 4096))->capture_default_str();
    sub->add_option("--v", a->nv, "Samples around the tube")->check(CLI::Range(8, 4096))->capture_default_str();
    sub->add_option("--R", a->R, "Main radius")->capture_default_str();
    sub->add_option("--r", a->r, "Tube radius")->capture_default_str();
    sub->add_option("-l,--level", a->level, "Foot-point tessellation level l of the MA")
        ->check(rangeOf(kFootLevel))
        ->capture_default_str();
    sub->add_option("--samples", a->samples, "Cross-section samples of the limit surface")
        ->check(CLI::Range(16, 100000))
        ->capture_default_str();
    sub->add_option("--start-level", a->startLevel, "Newton start-value tessellation level l'")
        ->check(rangeOf(kStartLevel))
        ->capture_default_str();
    sub->add_option("-m,--tol-exp", a->tolExp, "Tolerance exponent m: tau_mesh = D 10^-m")
        ->check(rangeOf(kTolExp))
        ->capture_default_str();
    sub->add_option("--methods", a->methods, "Comma-separated: smooth, poles, shrinking-points, power-shape")->capture_default_str();
    sub->add_flag("--force", a->force, "Run even if the foot-point count is above the limit");
    sub->add_flag("--no-plots", a->noPlots, "Write the CSVs and summary only");
    cmds.add(sub, [a, &g] { runTorus(*a, g); });
}

}  // namespace medialoop::cli
