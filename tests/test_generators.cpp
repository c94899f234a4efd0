// Generated shapes (torus, cuboid, icosphere), Loop refinement of control meshes (same limit
// surface, 4^k faces) and quadric decimation of CGAL meshes.
#include "TestUtil.h"

#include "medialoop/mesh/ControlMeshOps.h"
#include "medialoop/base/Errors.h"
#include "medialoop/surface/LimitSurface.h"
#include "medialoop/mesh/MeshValidation.h"
#include "medialoop/mesh/ShapeGenerators.h"

#include <gtest/gtest.h>

using namespace medialoop;
using namespace mltest;

namespace {

double signedVolume(const TriMesh& m) {
    double v = 0;
    for (const Tri& f : m.faces) v += m.points[f[0]].dot(m.points[f[1]].cross(m.points[f[2]]));
    return v / 6;
}

// Genus from the Euler characteristic with an independent edge count.
int genus(const TriMesh& m) {
    const int chi = int(m.points.size()) - undirectedEdgeCount(m) + int(m.faces.size());
    return (2 - chi) / 2;
}

void expectClosedManifold(const TriMesh& m) {
    EXPECT_EQ(checkClosedManifold(m), "");
    EXPECT_EQ(badEdgeCount(m.faces), 0);
}

// ---- Generators --------------------------------------------------------------------------

TEST(Generators, TorusIsRegularGenusOne) {
    for (auto [nu, nv] : {std::pair{12, 8}, std::pair{32, 16}, std::pair{128, 64}}) {
        SCOPED_TRACE(std::to_string(nu) + "x" + std::to_string(nv));
        const double R = 3, r = 1;
        const TriMesh m = makeTorus(R, r, nu, nv);
        EXPECT_EQ(int(m.points.size()), nu * nv);
        EXPECT_EQ(int(m.faces.size()), 2 * nu * nv);
        for (int val : valences(m)) EXPECT_EQ(val, 6);
        for (const auto& n : vertexNeighbours(m)) EXPECT_EQ(n.size(), 6u);
        expectClosedManifold(m);
        EXPECT_EQ(genus(m), 1);
        const MeshStatistics s = computeStatistics(m);
        EXPECT_EQ(s.genus, 1);
        EXPECT_EQ(s.extraordinaryVertices, 0);
        for (const Vec3& p : m.points) {
            const double rho = std::hypot(p.x(), p.y()) - R;
            EXPECT_NEAR(rho * rho + p.z() * p.z(), r * r, 1e-12);
        }
        // Outward, and an inscribed polyhedron: a little less than the torus volume 2 pi^2 R r^2.
        const double V = signedVolume(m), exact = 2 * M_PI * M_PI * R * r * r;
        EXPECT_GT(V, 0);
        EXPECT_LT(V, exact);
        EXPECT_GT(V, exact * (1 - 3.0 / nv));
    }
    EXPECT_THROW(makeTorus(1, 2, 8, 8), InputError);
    EXPECT_THROW(makeTorus(3, 1, 2, 8), InputError);
}

TEST(Generators, CuboidHasSixExtraordinaryVertices) {
    const double sx = 2, sy = 1, sz = 0.5;
    const TriMesh m = makeCuboid(sx, sy, sz);
    EXPECT_EQ(m.points.size(), 8u);
    EXPECT_EQ(m.faces.size(), 12u);
    expectClosedManifold(m);
    EXPECT_EQ(genus(m), 0);
    const std::vector<int> val = valences(m);
    int extraordinary = 0;
    for (std::size_t v = 0; v < val.size(); ++v) {
        if (val[v] != 6) {
            ++extraordinary;
            EXPECT_EQ(val[v], 4);
        }
        EXPECT_NEAR(std::abs(m.points[v].x()), sx / 2, 1e-15);
        EXPECT_NEAR(std::abs(m.points[v].y()), sy / 2, 1e-15);
        EXPECT_NEAR(std::abs(m.points[v].z()), sz / 2, 1e-15);
    }
    EXPECT_EQ(extraordinary, 6);
    EXPECT_EQ(computeStatistics(m).extraordinaryVertices, 6);
    // The two regular corners are the opposite corners (-,-,-) and (+,+,+).
    for (std::size_t v = 0; v < val.size(); ++v) {
        if (val[v] != 6) continue;
        const Vec3& p = m.points[v];
        EXPECT_TRUE((p.x() > 0 && p.y() > 0 && p.z() > 0) || (p.x() < 0 && p.y() < 0 && p.z() < 0)) << v;
    }
    EXPECT_NEAR(signedVolume(m), sx * sy * sz, 1e-14);
    // Each face lies in a face plane of the box.
    for (const Tri& f : m.faces) {
        const Vec3 n = (m.points[f[1]] - m.points[f[0]]).cross(m.points[f[2]] - m.points[f[0]]).normalized();
        EXPECT_NEAR(n.cwiseAbs().maxCoeff(), 1.0, 1e-15);
    }
    EXPECT_THROW(makeCuboid(0, 1, 1), InputError);
}

TEST(Generators, IcosphereOnUnitSphere) {
    for (int k = 0; k <= 4; ++k) {
        SCOPED_TRACE("level " + std::to_string(k));
        const TriMesh m = makeIcosphere(k);
        const int p4 = 1 << (2 * k);
        EXPECT_EQ(int(m.points.size()), 10 * p4 + 2);
        EXPECT_EQ(int(m.faces.size()), 20 * p4);
        for (const Vec3& p : m.points) EXPECT_NEAR(p.norm(), 1.0, 1e-12);
        expectClosedManifold(m);
        EXPECT_EQ(genus(m), 0);
        const MeshStatistics s = computeStatistics(m);
        EXPECT_EQ(s.valenceHistogram.at(5), 12);
        EXPECT_EQ(s.extraordinaryVertices, 12);
        EXPECT_GT(signedVolume(m), 0);
        EXPECT_LT(signedVolume(m), 4 * M_PI / 3);
        std::vector<std::array<double, 3>> sorted;
        for (const Vec3& p : m.points) sorted.push_back({p.x(), p.y(), p.z()});
        std::sort(sorted.begin(), sorted.end());
        EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end()) << "duplicate vertex";
    }
    EXPECT_THROW(makeIcosphere(9), InputError);
}

// ---- Loop refinement -------------------------------------------------------------------

// OpenSubdiv's refiner keeps the coarse vertices first; each new vertex is the child of one
// coarse edge, and is the only refined vertex adjacent to both of its endpoints. Returns
// that edge per refined vertex ({-1, -1} for the coarse vertices).
std::vector<std::pair<int, int>> parentEdges(const TriMesh& coarse, const TriMesh& fine) {
    const int V = int(coarse.points.size());
    std::vector<std::pair<int, int>> parent(fine.points.size(), {-1, -1});
    const auto nbrs = vertexNeighbours(fine);
    for (std::size_t v = V; v < fine.points.size(); ++v) {
        std::vector<int> old;
        for (int n : nbrs[v])
            if (n < V) old.push_back(n);
        if (old.size() == 2) parent[v] = {std::min(old[0], old[1]), std::max(old[0], old[1])};
    }
    return parent;
}

TEST(LoopRefine, MatchesIndependentLoopStepAndKeepsTheLimitSurface) {
    const std::vector<std::pair<std::string, TriMesh>> meshes = {
        {"torus", makeTorus(3, 1, 10, 6)},
        {"cuboid", makeCuboid(2, 1, 1)},
        {"bipyramid7", makeBipyramid(7, 3)},
        {"hand480", loadControlMesh(asset("hand480.off")).mesh}};
    for (const auto& [name, coarse] : meshes) {
        SCOPED_TRACE(name);
        const TriMesh fine = loopRefine(coarse, 1);
        const int V = int(coarse.points.size()), E = undirectedEdgeCount(coarse), F = int(coarse.faces.size());
        ASSERT_EQ(int(fine.points.size()), V + E);
        ASSERT_EQ(int(fine.faces.size()), 4 * F);
        expectClosedManifold(fine);
        EXPECT_EQ(genus(fine), genus(coarse));
        EXPECT_GT(signedVolume(fine), 0);  // orientation kept

        // Positions: the textbook rules, implemented in TestUtil.h.
        const Refined mine = loopStep(unrefined(coarse));
        std::map<std::pair<int, int>, int> myEdgeVertex;
        for (std::size_t f = 0; f < coarse.faces.size(); ++f)
            for (int i = 0; i < 3; ++i) {
                // Child face 3 of face f is (ab, bc, ca): its corner i is the midpoint of edge i.
                const Tri& c = mine.mesh.faces[4 * f + 3];
                myEdgeVertex[std::minmax(coarse.faces[f][i], coarse.faces[f][(i + 1) % 3])] = c[i];
            }
        const auto parent = parentEdges(coarse, fine);
        const double D = boundingBoxDiameter(coarse.points);
        double worst = 0;
        for (int v = 0; v < int(fine.points.size()); ++v) {
            const int mv = v < V ? v : myEdgeVertex.at(parent[v]);
            ASSERT_TRUE(v < V || parent[v].first >= 0) << "vertex " << v << " has no parent edge";
            worst = std::max(worst, (fine.points[v] - mine.mesh.points[mv]).norm());
        }
        EXPECT_LE(worst, 1e-13 * D);

        // Same limit surface: the refined surface at each refined control vertex (a corner of
        // its patches) equals the coarse surface at the vertex's coarse (u, v).
        LimitSurface::Options o;
        const LimitSurface cs(coarse, o), fs(fine, o);
        std::map<std::pair<int, int>, std::pair<int, int>> edgeOfFace;  // (min,max) -> (face, edge index)
        for (int f = 0; f < F; ++f)
            for (int j = 0; j < 3; ++j)
                edgeOfFace.emplace(std::minmax(coarse.faces[f][j], coarse.faces[f][(j + 1) % 3]), std::pair{f, j});
        double worstRegular = 0, worstIrregular = 0;
        for (int f = 0; f < int(fine.faces.size()); ++f)
            for (int i = 0; i < 3; ++i) {
                const int v = fine.faces[f][i];
                const Vec2 c = cornerUV(i);
                const Vec3 pf = fs.position(f, c.x(), c.y());
                Vec3 pc;
                bool regular;
                if (v < V) {
                    // Any coarse face at v, at that corner.
                    int cf = 0, ci = 0;
                    for (cf = 0; cf < F; ++cf) {
                        auto it = std::find(coarse.faces[cf].begin(), coarse.faces[cf].end(), v);
                        if (it != coarse.faces[cf].end()) {
                            ci = int(it - coarse.faces[cf].begin());
                            break;
                        }
                    }
                    const Vec2 uv = cornerUV(ci);
                    pc = cs.position(cf, uv.x(), uv.y());
                    regular = cs.patch(cf).regular;
                } else {
                    const auto [cf, j] = edgeOfFace.at(parent[v]);
                    const Vec2 uv = edgeUV(j, 0.5);
                    pc = cs.position(cf, uv.x(), uv.y());
                    regular = cs.patch(cf).regular;
                }
                double& w = regular ? worstRegular : worstIrregular;
                w = std::max(w, (pf - pc).norm() / D);
            }
        EXPECT_LE(worstRegular, 1e-12);
        EXPECT_LE(worstIrregular, 1e-12);  // dyadic level-1 points: sub-patch corners, exact too

        // Interior points: each fine face lies in one coarse face, affinely in (u, v). Over a
        // regular coarse patch (a box spline) the two surfaces agree exactly; over an
        // irregular one too, as long as the point is outside both Gregory end caps (within
        // 2^-6 of an extraordinary vertex), which holds for these sample points.
        double interiorRegular = 0, interiorIrregular = 0;
        for (int f = 0; f < int(fine.faces.size()); ++f) {
            std::set<int> coarseVerts;
            for (int v : fine.faces[f]) {
                if (v < V) coarseVerts.insert(v);
                else coarseVerts.insert({parent[v].first, parent[v].second});
            }
            ASSERT_EQ(coarseVerts.size(), 3u);
            int cf = -1;
            for (int g = 0; g < F && cf < 0; ++g)
                if (std::set<int>(coarse.faces[g].begin(), coarse.faces[g].end()) == coarseVerts) cf = g;
            ASSERT_GE(cf, 0);
            auto uvOfCoarseVertex = [&](int a) {
                return cornerUV(int(std::find(coarse.faces[cf].begin(), coarse.faces[cf].end(), a) - coarse.faces[cf].begin()));
            };
            std::array<Vec2, 3> cuv;
            for (int i = 0; i < 3; ++i) {
                const int v = fine.faces[f][i];
                cuv[i] = v < V ? uvOfCoarseVertex(v)
                               : Vec2(0.5 * (uvOfCoarseVertex(parent[v].first) + uvOfCoarseVertex(parent[v].second)));
            }
            for (const Vec2& st : {Vec2(1.0 / 3, 1.0 / 3), Vec2(0.2, 0.7), Vec2(0.6, 0.1)}) {
                const Vec2 uv = (1 - st.x() - st.y()) * cuv[0] + st.x() * cuv[1] + st.y() * cuv[2];
                const double e = (fs.position(f, st.x(), st.y()) - cs.position(cf, uv.x(), uv.y())).norm() / D;
                double& w = cs.patch(cf).regular ? interiorRegular : interiorIrregular;
                w = std::max(w, e);
            }
        }
        EXPECT_LE(interiorRegular, 1e-12);
        EXPECT_LE(interiorIrregular, 1e-12);
        std::printf("[ loop refine ] %-8s interior points: regular %.1e D, irregular %.1e D\n", name.c_str(),
                    interiorRegular, interiorIrregular);
        std::printf("[ loop refine ] %-8s refined vs coarse limit: regular %.1e D, irregular %.1e D\n", name.c_str(),
                    worstRegular, worstIrregular);
    }
}

TEST(LoopRefine, FaceAndVertexCountsForSeveralSteps) {
    const TriMesh coarse = loadControlMesh(asset("eight400.off")).mesh;
    TriMesh expected = coarse;
    for (int k = 0; k <= 3; ++k) {
        SCOPED_TRACE("times " + std::to_string(k));
        const TriMesh fine = loopRefine(coarse, k);
        EXPECT_EQ(fine.faces.size(), coarse.faces.size() << (2 * k));
        EXPECT_EQ(fine.points.size(), expected.points.size());
        expectClosedManifold(fine);
        EXPECT_EQ(genus(fine), 2);
        // The extraordinary vertices stay the coarse ones.
        EXPECT_EQ(computeStatistics(fine).extraordinaryVertices, computeStatistics(coarse).extraordinaryVertices);
        if (k < 3) expected = loopStep(unrefined(expected)).mesh;
    }
    EXPECT_THROW(loopRefine(coarse, 7), InputError);
    EXPECT_THROW(loopRefine(coarse, -1), InputError);
}

// ---- Decimation ------------------------------------------------------------------------

TEST(Decimation, HitsTheFaceCountAndStaysClosedManifold) {
    for (auto [name, target] : {std::pair{std::string("hand.off"), 480}, std::pair{std::string("elephant.off"), 1000},
                                std::pair{std::string("knot1.off"), 800}}) {
        SCOPED_TRACE(name);
        const ValidatedMesh in = loadControlMesh(cgalMesh(name));
        const TriMesh out = decimate(in.mesh, target);
        EXPECT_NEAR(double(out.faces.size()), double(target), 0.02 * target);
        expectClosedManifold(out);
        EXPECT_EQ(genus(out), in.stats.genus);
        EXPECT_GT(signedVolume(out), 0);
        PolygonSoup soup{out.points, {}};
        for (const Tri& f : out.faces) soup.polygons.push_back({f[0], f[1], f[2]});
        const ValidatedMesh checked = validateControlMesh(soup);
        EXPECT_TRUE(checked.warnings.empty());
        // Same overall shape: bounding box and volume within a few per cent.
        EXPECT_NEAR(checked.stats.diameter, in.stats.diameter, 0.05 * in.stats.diameter);
        EXPECT_NEAR(checked.stats.signedVolume, in.stats.signedVolume, 0.05 * in.stats.signedVolume);
    }
}

TEST(Decimation, TrivialAndInvalidTargets) {
    const TriMesh cube = makeCuboid(1, 1, 1);
    const TriMesh same = decimate(cube, 100);
    EXPECT_EQ(same.faces, cube.faces);
    EXPECT_THROW(decimate(cube, 3), InputError);
}

}  // namespace
