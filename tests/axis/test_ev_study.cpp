// The EV study (medial/EvStudy.h, `medialoop study ev`): maximal radii on rays toward
// singular extraordinary vertices shrink like the eigen-analysis says with the exact Loop
// evaluator and flatten inside Bfr's Gregory caps; the CLI's files and its errors.
#include "medialoop/base/Errors.h"
#include "medialoop/medial/EvStudy.h"
#include "medialoop/mesh/MeshIO.h"
#include "medialoop/mesh/ShapeGenerators.h"
#include "medialoop/surface/PatchBvh.h"
#include "support/Cli.h"
#include "TestUtil.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace medialoop;
using namespace mltest;

namespace {

struct Measured {
    EvCurve curve;
    LogLogFit inner, outer, min;
    double theory = 0;
};

// One ray per valence of MESH (the first EV of each) on one surface.
std::vector<Measured> measure(const TriMesh& mesh, LimitSurface::Evaluator ev, int approx, int valence) {
    LimitSurface::Options o;
    o.evaluator = ev;
    o.approxLevelSmooth = approx;
    const LimitSurface s(mesh, o);
    const PatchBvh bvh(s, 8);
    std::vector<ExtraordinaryVertex> evs;
    for (const auto& e : extraordinaryVertices(mesh))
        if (e.eigen.valence == valence) {
            evs.push_back(e);
            break;
        }
    EvStudyOptions so;
    so.spheres.startLevel = 8;
    so.spheres.tolExp = 12;
    const auto curves = studyRays(s, bvh, nullptr, evRays(mesh, evs), so);
    const double lo = std::ldexp(1.0, -so.finestExp), hi = std::ldexp(1.0, -(so.finestExp - so.fitOctaves));
    std::vector<Measured> out;
    for (const auto& c : curves) {
        Measured m;
        m.curve = c;
        std::vector<double> mn(c.rho.size());
        for (std::size_t k = 0; k < mn.size(); ++k) mn[k] = std::min(c.inner[k], c.outer[k]);
        m.inner = fitLogLog(c.rho, c.inner, lo, hi);
        m.outer = fitLogLog(c.rho, c.outer, lo, hi);
        m.min = fitLogLog(c.rho, mn, lo, hi);
        m.theory = theoryExponent(c.eigen, ev == LimitSurface::Evaluator::Bfr ? approx : 0, lo, hi);
        out.push_back(m);
    }
    return out;
}

// rho = 2^-(k+1) is index k.
double at(const std::vector<double>& v, int exp) { return v[std::size_t(exp - 1)]; }

}  // namespace

TEST(EvStudy, SelectionKeepsOneEvPerValenceAndIsDeterministic) {
    const TriMesh m = makeBipyramid(8, 3);  // 2 EVs of valence 8, 8 of valence 4
    const auto all = selectStudyVertices(m, 0);
    EXPECT_EQ(all.size(), 10u);
    const auto two = selectStudyVertices(m, 2);
    ASSERT_EQ(two.size(), 2u);
    EXPECT_NE(two[0].eigen.valence, two[1].eigen.valence);
    const auto five = selectStudyVertices(m, 5);
    EXPECT_EQ(five.size(), 5u);
    EXPECT_EQ(selectStudyVertices(m, 5)[4].vertex, five[4].vertex);
}

TEST(EvStudy, ParsesEvaluatorsAndRejectsImpossibleOnes) {
    EXPECT_EQ(parseEvEvaluator("exact").name(), "exact");
    EXPECT_EQ(parseEvEvaluator("bfr:3").approxLevel, 3);
    EXPECT_THROW(parseEvEvaluator("bfr:0"), InputError);
    EXPECT_THROW(parseEvEvaluator("bfr:11"), InputError);
    EXPECT_THROW(parseEvEvaluator("bfr:x"), InputError);
    EXPECT_THROW(parseEvEvaluator("gregory"), InputError);
}

TEST(EvStudy, FitRecoversAPowerLaw) {
    std::vector<double> rho, r;
    for (int k = 1; k <= 20; ++k) rho.push_back(std::ldexp(1.0, -k)), r.push_back(0.3 * std::pow(rho.back(), 0.7));
    r[19] = std::numeric_limits<double>::infinity();  // unbounded: skipped
    const LogLogFit f = fitLogLog(rho, r, std::ldexp(1.0, -20), std::ldexp(1.0, -10));
    EXPECT_NEAR(f.exponent, 0.7, 1e-12);
    EXPECT_EQ(f.points, 10);
}

// Exact Loop surface, singular EVs of a perturbed bipyramid (the jitter gives the ring the
// generic j = 2 and outer-eigenvector components that a symmetric mesh would hide):
// - valence 8: the cos 2theta saddle, nu = mu = 3/8 > lambda1^2, theory rho^0.30 on both sides;
// - valence 3: the outer eigenvalue 1/8 > lambda1^2 = 1/16, theory rho^1 on the side the
//   cone-like point bends to (the other side keeps its global radius), hence the "min" side.
// Over rho = 2^-4 .. 2^-20 either law shrinks the radius by 2^(16 x) >= 2^4.8: at least 4x.
// The fitted slope over the finest 10 octaves is within 0.5 of theory (the sub-leading
// eigenvalues decay like (lambda'/nu)^k, leaving a few per cent at k >= 10).
TEST(EvStudy, ExactRadiiShrinkAtSingularEvsAsTheoryPredicts) {
    for (int n : {8, 3}) {
        const auto ms = measure(makeBipyramid(n, 5), LimitSurface::Evaluator::Exact, 6, n);
        ASSERT_EQ(ms.size(), 1u);
        const Measured& m = ms[0];
        SCOPED_TRACE("valence " + std::to_string(n));
        EXPECT_FALSE(m.curve.eigen.boundedCurvature);
        const bool shrinks = at(m.curve.inner, 20) * 4 <= at(m.curve.inner, 4) ||
                             at(m.curve.outer, 20) * 4 <= at(m.curve.outer, 4);
        EXPECT_TRUE(shrinks) << "inner " << at(m.curve.inner, 4) << " -> " << at(m.curve.inner, 20) << ", outer "
                             << at(m.curve.outer, 4) << " -> " << at(m.curve.outer, 20);
        EXPECT_GT(m.theory, 0.25);
        EXPECT_NEAR(m.min.exponent, m.theory, 0.5) << "inner " << m.inner.exponent << " outer " << m.outer.exponent;
    }
}

// Bfr at approximation level 2: below rho = 2^-2 the Gregory cap's curvature is bounded, so
// the radius is flat over the finest decades at the same singular EV.
TEST(EvStudy, BfrRadiiFlattenInsideTheGregoryCap) {
    const auto ms = measure(makeBipyramid(8, 5), LimitSurface::Evaluator::Bfr, 2, 8);
    ASSERT_EQ(ms.size(), 1u);
    const Measured& m = ms[0];
    EXPECT_EQ(m.theory, 0.0);
    // The apex is convex: its outer sphere is unbounded (no fit, NaN); every finite side is flat.
    int finite = 0;
    for (const LogLogFit* f : {&m.inner, &m.outer})
        if (!std::isnan(f->exponent)) {
            ++finite;
            EXPECT_NEAR(f->exponent, 0.0, 0.1);
        }
    EXPECT_GE(finite, 1);
}

TEST(EvStudyCli, WritesTheDocumentedHeaders) {
    TempDir t;
    writeMesh(t.str("bip.obj"), makeBipyramid(8, 5));
    const std::string out = t.str("o");
    const CliResult r = runCli("-q study ev " + shellQuote(t.str("bip.obj")) + " --out " + shellQuote(out) +
                               " --evaluators exact,bfr:2 --level 2 --max-evs 2 --finest 12 --fit-octaves 6 --no-plots" +
                               t.cache());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto ev = lines(slurp(fs::path(out) / "ev.csv"));
    const auto fit = lines(slurp(fs::path(out) / "ev_fit.csv"));
    ASSERT_FALSE(ev.empty());
    ASSERT_FALSE(fit.empty());
    EXPECT_EQ(ev[0], "vertex,valence,evaluator,side,rho,radius,lfs");
    EXPECT_EQ(fit[0], "vertex,valence,evaluator,side,exponent,theory");
    EXPECT_EQ(ev.size(), 1u + 2 * 2 * 2 * 12);  // EVs x evaluators x sides x rhos
    EXPECT_EQ(fit.size(), 1u + 2 * 2 * 3);      // EVs x evaluators x {inner, outer, min}
    EXPECT_TRUE(fs::exists(fs::path(out) / "summary.json"));
}

TEST(EvStudyCli, RejectsImpossibleParametersWithOneLineAndWritesNothing) {
    TempDir t;
    writeMesh(t.str("bip.obj"), makeBipyramid(8, 5));
    writeMesh(t.str("torus.obj"), makeTorus(3, 1, 12, 8));
    for (const std::string& args :
         {"study ev " + shellQuote(t.str("bip.obj")) + " --evaluators bfr:0",
          "study ev " + shellQuote(t.str("bip.obj")) + " --evaluators exact,bfr:11",
          "study ev " + shellQuote(t.str("bip.obj")) + " --evaluators gregory",
          "study ev " + shellQuote(t.str("torus.obj"))}) {
        const std::string out = t.str("o");
        const CliResult r = runCli(args + " --out " + shellQuote(out) + t.cache());
        EXPECT_EQ(r.exitCode, 2) << args;
        EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
        EXPECT_EQ(r.err.rfind("medialoop: error: ", 0), 0u) << r.err;
        EXPECT_FALSE(fs::exists(out)) << args;
    }
}
