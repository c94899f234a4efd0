// Control-mesh input and validation: every bad input under tests/data/bad/ is rejected by
// the library with an InputError naming the problem, and by the CLI with exit code 2, one
// "medialoop: error:" line and no output file. Inward meshes are flipped with a warning;
// one mesh read as OBJ, OFF, PLY (ASCII, binary) and STL gives the same statistics.
#include "TestUtil.h"
#include "support/Cli.h"

#include "medialoop/base/Errors.h"
#include "medialoop/mesh/MeshIO.h"
#include "medialoop/mesh/MeshValidation.h"
#include "medialoop/surface/SelfIntersection.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <functional>
#include <fstream>
#include <numeric>
#include <regex>
#include <sstream>

using namespace medialoop;
using namespace mltest;
namespace fs = std::filesystem;

namespace {

std::string bad(const std::string& name) { return testData("bad/" + name); }
std::string good(const std::string& name) { return testData("good/" + name); }

// One scratch folder for the process's outputs.
fs::path scratchDir() {
    static const TempDir dir("validation");
    return dir.path;
}

std::string loadError(const std::string& path) {
    try {
        loadControlMesh(path);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

struct BadCase {
    std::string file;     // under tests/data/bad/ (or a path that does not exist)
    std::string problem;  // what the message must name
};

const std::vector<BadCase> kBadCases = {
    {"quad_faces.off", "non-triangle faces"},
    {"open_octahedron.off", "open mesh"},
    {"nonmanifold_edge.off", "edges shared by more than two faces"},
    {"nonmanifold_vertex.off", "vertices whose faces form more than one fan"},
    {"inconsistent_orientation.off", "inconsistently oriented mesh"},
    {"disconnected.off", "disconnected mesh"},
    {"zero_area_face.off", "zero-area faces"},
    {"duplicate_face.off", "duplicate faces"},
    {"nan_coordinate_binary.ply", "non-finite coordinates"},
    // CGAL's ASCII readers reject "nan" without saying why; the message names it.
    {"nan_coordinate.obj", "vertex 3 has 'nan' where a coordinate should be"},
    {"nan_coordinate.off", "vertex 1 has 'nan' where a coordinate should be"},  // was "vertex 1 has 0 numbers"
    {"inf_coordinate.off", "vertex 2 has '-inf' where a coordinate should be"},
    {"too_few_faces.off", "too few faces"},
    {"empty.off", "empty file"},
    {"garbage.off", "corrupt or unreadable off file"},
    {"does_not_exist.off", "missing file"},
    {"tetrahedron.xyz", "unsupported mesh format"},
    {"index_out_of_range.obj", "index out of range"},
    {"index_out_of_range.off", "corrupt or unreadable off file"},  // CGAL's OFF reader hides the index
    // A valid cube far outside double's comfortable range: a range message, not "zero-area".
    {"cube_scaled_1e150.off", "coordinates out of the supported range"},
    {"cube_scaled_1e-100.off", "coordinates out of the supported range"},
    {"coincident_vertices.off", "coincident vertices"},  // two cube corners at the origin
    {"zero_volume_tetrahedron.off", "zero-volume mesh"},  // four coplanar points, closed
    {"valence_70.off", "exceeds the supported maximum 64"},  // apexes of a 70-gon bipyramid
    // Found by fuzzing: CGAL's PLY reader crashed on this header, its OFF reader casts -1 to size_t.
    {"property_before_element.ply", "a property before any element"},
    {"negative_facet_size.off", "corrupt or unreadable off file"},
    // Header counts the file cannot hold (CGAL would allocate gigabytes before reading).
    {"huge_vertex_count.off", "header declares 1000000000 vertices and 12 faces, more than the"},
    {"huge_face_count_binary.off", "header declares 3 vertices and 2147483647 faces, more than the"},
    {"negative_vertex_count_binary.off", "negative vertex count -1 in the header"},
    {"huge_face_count.ply", "element 'face' declares 3000000000 items, more than the"},
    {"huge_vertex_count_binary.ply", "element 'vertex' declares 100000000 items, more than the"},
    // Counts inside the data, which CGAL also resizes to before reading (found by fuzzing).
    {"huge_face_size.off", "face 0 declares 1000000000 vertices, more than the file's 222 bytes can hold"},
    {"huge_list_count.ply", "face 0 has a 'vertex_indices' list of 4000000000 values, more than the"},
    {"negative_list_count_binary.ply", "face 1 has a 'vertex_indices' list of 18446744073709551615 values"},
    {"integer_coordinate.ply", "vertex property 'z' has type int, expected float or double"},  // CGAL: null deref
    // CGAL looks a property up by name and dereferences a failed cast to the type it expects.
    {"misnamed_format_keyword_binary.ply", "face 0 has a 'vertex_indices' list of 908080160 values"},  // fuzzer: CGAL reads line 2's format whatever its keyword
    {"list_coordinate.ply", "vertex property 'z' has type list uchar float, expected float or double"},  // fuzzer find
    {"list_halfedge_source.ply", "halfedge property 'source' has type list uchar uint, expected uint"},
    {"mixed_colour_types.ply", "vertex property 'green' has type float, expected uchar"},
    {"face_colour_short_green.ply", "face property 'green' has type short, expected uchar"},
    // CGAL's COFF colour parsing reads past a line's numbers (heap overflow) on these lines.
    {"two_colour_entries.off", "vertex 0 has 2 colour entries (0, 1, 3 or 4)"},
    {"negative_colour_index.off", "vertex 0 has a colour index outside [0, 2^31)"},  // CGAL read before its colour table
    {"short_coloured_vertex.off", "vertex 1 has 1 numbers, fewer than 3"},
    // CGAL reads on from an ended stream and resizes a face to the uninitialised count it got.
    {"no_end_header.ply", "no end_header line"},
    {"truncated_faces_binary.off", "the file ends in face 3"},
    {"truncated_faces_binary.ply", "face 3 of 4 is cut off or unreadable at 'vertex_indices'"},
    // Read by type as CGAL does: "-0.5-2" is the float -0.5, then the uint32 count -2 = 2^32 - 2.
    {"negative_ascii_list_count.ply", "vertex 0 has a 'extra' list of 4294967294 values"},
    {"cut_off_coloured_vertex.off", "the file ends in vertex 0"},
    {"uncoloured_face_after_coloured.off", "face 1 has no colour after coloured ones"},  // CGAL's sticky flag
};

class BadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadInput, LibraryThrowsInputErrorNamingTheProblem) {
    const BadCase& c = GetParam();
    EXPECT_EQ(fs::exists(bad(c.file)), c.file != "does_not_exist.off");
    const std::string msg = loadError(bad(c.file));
    ASSERT_FALSE(msg.empty()) << "no InputError for " << c.file;
    EXPECT_NE(msg.find(c.problem), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
}

TEST_P(BadInput, CliExitsTwoWithOneErrorLineAndWritesNothing) {
    const BadCase& c = GetParam();
    const CliResult v = runCli("validate " + shellQuote(bad(c.file)));
    EXPECT_EQ(v.exitCode, 2);
    const auto errLines = lines(v.err);
    ASSERT_EQ(errLines.size(), 1u) << v.err;
    EXPECT_EQ(errLines[0].rfind("medialoop: error:", 0), 0u) << errLines[0];
    EXPECT_NE(errLines[0].find(c.problem), std::string::npos) << errLines[0];
    EXPECT_EQ(errLines[0], "medialoop: error: " + loadError(bad(c.file)));

    const fs::path out = scratchDir() / ("out-" + c.file + ".obj");
    const CliResult t = runCli("tessellate " + shellQuote(bad(c.file)) + " -o " + shellQuote(out.string()));
    EXPECT_EQ(t.exitCode, 2);
    EXPECT_EQ(lines(t.err).size(), 1u) << t.err;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(temporaryPathFor(out.string())));
}

INSTANTIATE_TEST_SUITE_P(AllBadFiles, BadInput, ::testing::ValuesIn(kBadCases),
                         [](const ::testing::TestParamInfo<BadCase>& info) {
                             std::string n = info.param.file;
                             for (char& ch : n)
                                 if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                             return n;
                         });

// ---- The structural messages against independent counts on the soup -----------------

std::map<std::pair<int, int>, int> undirectedUse(const PolygonSoup& s) {
    std::map<std::pair<int, int>, int> use;
    for (const auto& p : s.polygons)
        for (std::size_t i = 0; i < p.size(); ++i) ++use[std::minmax(p[i], p[(i + 1) % p.size()])];
    return use;
}

TEST(ValidationMessages, OpenMeshNamesTheBorderEdgeCountAndAnEdge) {
    const std::string msg = loadError(bad("open_octahedron.off"));
    std::smatch m;
    ASSERT_TRUE(std::regex_match(msg, m, std::regex(R"(open mesh: (\d+) border edges \(first: vertices (\d+)-(\d+)\))")))
        << msg;
    const auto use = undirectedUse(readPolygonSoup(bad("open_octahedron.off")));
    const int border = int(std::count_if(use.begin(), use.end(), [](const auto& kv) { return kv.second == 1; }));
    EXPECT_EQ(std::stoi(m[1]), border);
    EXPECT_EQ(border, 3);  // one missing triangle
    const int a = std::stoi(m[2]), b = std::stoi(m[3]);
    EXPECT_LT(a, b);
    EXPECT_EQ(use.at({a, b}), 1) << "named edge is not a border edge";
}

TEST(ValidationMessages, NonManifoldEdgeIsNamed) {
    const std::string msg = loadError(bad("nonmanifold_edge.off"));
    std::smatch m;
    ASSERT_TRUE(std::regex_search(msg, m, std::regex(R"((\d+) edges shared by more than two faces \(first: vertices (\d+)-(\d+)\))")))
        << msg;
    const auto use = undirectedUse(readPolygonSoup(bad("nonmanifold_edge.off")));
    EXPECT_EQ(std::stoi(m[1]), int(std::count_if(use.begin(), use.end(), [](const auto& kv) { return kv.second > 2; })));
    EXPECT_GT(use.at({std::stoi(m[2]), std::stoi(m[3])}), 2);
}

TEST(ValidationMessages, NonManifoldVertexIsTheSharedApex) {
    const std::string msg = loadError(bad("nonmanifold_vertex.off"));
    std::smatch m;
    ASSERT_TRUE(std::regex_search(msg, m, std::regex(R"(first: vertex (\d+)\))"))) << msg;
    // The only vertex used by both tetrahedra.
    const PolygonSoup s = readPolygonSoup(bad("nonmanifold_vertex.off"));
    std::set<int> first, second;
    for (std::size_t f = 0; f < s.polygons.size(); ++f)
        for (int v : s.polygons[f]) (f < 4 ? first : second).insert(v);
    std::vector<int> shared;
    std::set_intersection(first.begin(), first.end(), second.begin(), second.end(), std::back_inserter(shared));
    ASSERT_EQ(shared.size(), 1u);
    EXPECT_EQ(std::stoi(m[1]), shared[0]);
}

TEST(ValidationMessages, DisconnectedCountsComponents) {
    const std::string msg = loadError(bad("disconnected.off"));
    std::smatch m;
    ASSERT_TRUE(std::regex_search(msg, m, std::regex(R"(disconnected mesh: (\d+) connected components)"))) << msg;
    // Independent union-find over the soup.
    const PolygonSoup s = readPolygonSoup(bad("disconnected.off"));
    std::vector<int> parent(s.points.size());
    std::iota(parent.begin(), parent.end(), 0);
    std::function<int(int)> find = [&](int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
    for (const auto& p : s.polygons)
        for (int v : p) parent[find(v)] = find(p[0]);
    std::set<int> roots;
    for (std::size_t v = 0; v < s.points.size(); ++v) roots.insert(find(int(v)));
    EXPECT_EQ(std::stoi(m[1]), int(roots.size()));
    EXPECT_EQ(roots.size(), 2u);
}

TEST(ValidationMessages, SoupWithNaNAndOutOfRangeFirstFace) {
    PolygonSoup s;
    s.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, std::nan(""))};
    s.polygons = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
    try {
        validateControlMesh(s);
        FAIL() << "NaN accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), "non-finite coordinates: 1 vertices (first: vertex 3)");
    }
}

// ---- Repairs ---------------------------------------------------------------------------

double signedVolume(const TriMesh& m) {
    double v = 0;
    for (const Tri& f : m.faces) v += m.points[f[0]].dot(m.points[f[1]].cross(m.points[f[2]]));
    return v / 6;
}

TEST(Validation, InwardMeshIsFlippedWithAWarning) {
    const PolygonSoup soup = readPolygonSoup(good("inward_tetrahedron.off"));
    TriMesh raw;
    raw.points = soup.points;
    for (const auto& p : soup.polygons) raw.faces.push_back({p[0], p[1], p[2]});
    ASSERT_LT(signedVolume(raw), 0);

    const ValidatedMesh vm = loadControlMesh(good("inward_tetrahedron.off"));
    ASSERT_EQ(vm.warnings.size(), 1u);
    EXPECT_NE(vm.warnings[0].find("flipped"), std::string::npos);
    EXPECT_NEAR(signedVolume(vm.mesh), -signedVolume(raw), 1e-15);
    EXPECT_NEAR(vm.stats.signedVolume, 1.0 / 6.0, 1e-15);
    for (std::size_t f = 0; f < raw.faces.size(); ++f) {
        // Same triangle, opposite orientation.
        const Tri& a = raw.faces[f];
        const Tri& b = vm.mesh.faces[f];
        EXPECT_EQ(a[0], b[0]);
        EXPECT_EQ(a[1], b[2]);
        EXPECT_EQ(a[2], b[1]);
    }
    EXPECT_EQ(checkClosedManifold(vm.mesh), "");

    const CliResult r = runCli("validate " + shellQuote(good("inward_tetrahedron.off")));
    EXPECT_EQ(r.exitCode, 0);
    const auto errLines = lines(r.err);
    ASSERT_EQ(errLines.size(), 1u) << r.err;
    EXPECT_EQ(errLines[0].rfind("medialoop: warning:", 0), 0u);
    EXPECT_NE(errLines[0].find("flipped"), std::string::npos);
    EXPECT_NE(r.out.find("valid control mesh"), std::string::npos);
    // --quiet suppresses the warning.
    EXPECT_EQ(runCli("--quiet validate " + shellQuote(good("inward_tetrahedron.off"))).err, "");
}

TEST(Validation, UnusedVerticesAreDroppedWithAWarning) {
    PolygonSoup s;
    s.points = {Vec3(9, 9, 9), Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
    s.polygons = {{1, 3, 2}, {1, 2, 4}, {2, 3, 4}, {1, 4, 3}};
    const ValidatedMesh vm = validateControlMesh(s);
    EXPECT_EQ(vm.mesh.points.size(), 4u);
    EXPECT_EQ(vm.stats.vertices, 4);
    ASSERT_EQ(vm.warnings.size(), 1u);
    EXPECT_NE(vm.warnings[0].find("dropped 1"), std::string::npos);
    EXPECT_NEAR(vm.stats.diameter, std::sqrt(3.0), 1e-15);  // the unused far vertex is gone
}

// ---- Formats ---------------------------------------------------------------------------

TEST(MeshFormats, SameStatisticsFromEveryFormat) {
    using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
    const ValidatedMesh ref = loadControlMesh(asset("eight400.off"));
    std::vector<Kernel::Point_3> pts;
    for (const Vec3& p : ref.mesh.points) pts.emplace_back(p.x(), p.y(), p.z());
    std::vector<std::vector<std::size_t>> polys;
    for (const Tri& f : ref.mesh.faces) polys.push_back({std::size_t(f[0]), std::size_t(f[1]), std::size_t(f[2])});

    const fs::path dir = scratchDir();
    const auto prec = CGAL::parameters::stream_precision(17);
    struct Written {
        std::string path;
        bool singlePrecision;
    };
    std::vector<Written> files = {{(dir / "m.off").string(), false},      {(dir / "m.obj").string(), false},
                                  {(dir / "m_ascii.ply").string(), false}, {(dir / "m_binary.ply").string(), false},
                                  {(dir / "m_ascii.stl").string(), true},  {(dir / "m_binary.stl").string(), true}};
    ASSERT_TRUE(CGAL::IO::write_OFF(files[0].path, pts, polys, prec));
    ASSERT_TRUE(CGAL::IO::write_OBJ(files[1].path, pts, polys, prec));
    ASSERT_TRUE(CGAL::IO::write_PLY(files[2].path, pts, polys, prec.use_binary_mode(false)));
    ASSERT_TRUE(CGAL::IO::write_PLY(files[3].path, pts, polys, CGAL::parameters::use_binary_mode(true)));
    ASSERT_TRUE(CGAL::IO::write_STL(files[4].path, pts, polys, prec.use_binary_mode(false)));
    ASSERT_TRUE(CGAL::IO::write_STL(files[5].path, pts, polys, CGAL::parameters::use_binary_mode(true)));
    // The binary files really are binary.
    EXPECT_NE(slurp(files[3].path).find("format binary"), std::string::npos);

    // And the library's own writers round-trip too.
    for (const char* ext : {".off", ".ply", ".stl", ".obj"}) {
        const std::string p = (dir / (std::string("w") + ext)).string();
        writeMesh(p, ref.mesh);
        files.push_back({p, std::string(ext) == ".stl"});
    }
    const MeshStatistics& s0 = ref.stats;
    for (const auto& [path, single] : files) {
        SCOPED_TRACE(path);
        const ValidatedMesh vm = loadControlMesh(path);
        const MeshStatistics& s = vm.stats;
        EXPECT_TRUE(vm.warnings.empty());
        EXPECT_EQ(s.vertices, s0.vertices);
        EXPECT_EQ(s.edges, s0.edges);
        EXPECT_EQ(s.faces, s0.faces);
        EXPECT_EQ(s.genus, s0.genus);
        EXPECT_EQ(s.genus, 2);
        EXPECT_EQ(s.valenceHistogram, s0.valenceHistogram);
        EXPECT_EQ(s.extraordinaryVertices, s0.extraordinaryVertices);
        const double tol = single ? 1e-6 : 1e-14;  // STL stores single-precision floats
        EXPECT_NEAR(s.diameter, s0.diameter, tol * s0.diameter);
        EXPECT_NEAR(s.signedVolume, s0.signedVolume, 10 * tol * std::abs(s0.signedVolume));
    }
}

// The header checks are bounds, not guesses: a binary OFF tetrahedron whose bytes are exactly
// what its header declares loads; declaring one face more than the bytes hold is refused,
// while the same extra face in a file with the bytes for it gets past the check to CGAL.
std::string binaryOffTetrahedron(std::int32_t faces) {
    auto be32 = [](std::string& s, std::uint32_t v) {
        for (int shift = 24; shift >= 0; shift -= 8) s += char((v >> shift) & 0xff);
    };
    auto f32 = [&](std::string& s, float f) {
        std::uint32_t u;
        std::memcpy(&u, &f, 4);
        be32(s, u);
    };
    std::string s = "OFF BINARY\n";
    be32(s, 4), be32(s, std::uint32_t(faces)), be32(s, 0);
    const float xyz[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (const auto& p : xyz) f32(s, p[0]), f32(s, p[1]), f32(s, p[2]);
    const std::uint32_t tris[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    for (const auto& t : tris) be32(s, 3), be32(s, t[0]), be32(s, t[1]), be32(s, t[2]);
    return s;
}

void writeFile(const fs::path& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; }

TEST(MeshFormats, OffHeaderCountsAreCheckedAgainstTheBytesThatFollow) {
    const fs::path exact = scratchDir() / "tetra_binary.off";
    writeFile(exact, binaryOffTetrahedron(4));
    EXPECT_EQ(loadControlMesh(exact.string()).stats.faces, 4);

    // After the header: 4 vertices * 12 bytes + 4 faces * 16 bytes = 112 bytes, room for at
    // most (112 - 48) / 4 = 16 faces of a 4-byte size each.
    const fs::path tooMany = scratchDir() / "tetra_binary_17.off";
    writeFile(tooMany, binaryOffTetrahedron(17));
    const std::string msg = loadError(tooMany.string());
    EXPECT_NE(msg.find("header declares 4 vertices and 17 faces, more than the 112 bytes after it can hold"),
              std::string::npos)
        << msg;
    const fs::path atTheBound = scratchDir() / "tetra_binary_16.off";
    writeFile(atTheBound, binaryOffTetrahedron(16));
    const std::string cgalMsg = loadError(atTheBound.string());  // CGAL's own failure: the data ends
    EXPECT_NE(cgalMsg.find("corrupt or unreadable off file"), std::string::npos) << cgalMsg;
    EXPECT_EQ(cgalMsg.find("more than the"), std::string::npos) << cgalMsg;
}

TEST(MeshFormats, WriteObjIsAtomicAndCarriesNormals) {
    const ValidatedMesh ref = loadControlMesh(good("inward_tetrahedron.off"));
    const fs::path p = scratchDir() / "normals.obj";
    std::vector<Vec3> normals(ref.mesh.points.size(), Vec3(0, 0, 1));
    ObjWriteOptions o;
    o.normals = &normals;
    o.header = "line one\nline two";
    writeObj(p.string(), ref.mesh, o);
    EXPECT_FALSE(fs::exists(temporaryPathFor(p.string())));
    const std::string text = slurp(p);
    EXPECT_EQ(text.rfind("# line one\n# line two\n", 0), 0u);
    EXPECT_NE(text.find("f 1//1"), std::string::npos);
    const ValidatedMesh back = loadControlMesh(p.string());
    EXPECT_EQ(back.stats.faces, 4);
    EXPECT_THROW(writeMesh((scratchDir() / "x.xyz").string(), ref.mesh), InputError);
}

// A folded control mesh (one icosphere vertex pushed through the far side: a spike of the
// limit surface pierces the sphere) is a valid mesh whose limit surface intersects itself:
// CGAL finds crossing triangle pairs on its tessellation, validate states it as one warning
// and in the JSON; an embedded surface has none.
TEST(SelfIntersection, FoldedLimitSurfaceIsStatedInValidate) {
    const ValidatedMesh folded = loadControlMesh(good("folded_icosphere.off"));
    EXPECT_GT(checkSelfIntersections(LimitSurface(folded.mesh), 6).intersectingPairs, 0);
    const ValidatedMesh sphere = loadControlMesh(asset("eight400.off"));
    EXPECT_EQ(checkSelfIntersections(LimitSurface(sphere.mesh), 6).intersectingPairs, 0);

    const CliResult r = runCli("--json validate " + shellQuote(good("folded_icosphere.off")));
    EXPECT_EQ(r.exitCode, 0) << r.err;
    const std::vector<std::string> err = lines(r.err);
    ASSERT_EQ(err.size(), 1u) << r.err;
    EXPECT_EQ(err[0].rfind("medialoop: warning: the limit surface intersects itself: ", 0), 0u) << err[0];
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_TRUE(j.at("limit_surface").at("self_intersecting").get<bool>());
    EXPECT_GT(j.at("limit_surface").at("intersecting_triangle_pairs").get<long>(), 0);
    const CliResult ok = runCli("--json validate " + shellQuote(asset("eight400.off")));
    EXPECT_FALSE(nlohmann::json::parse(ok.out).at("limit_surface").at("self_intersecting").get<bool>());
}

}  // namespace
