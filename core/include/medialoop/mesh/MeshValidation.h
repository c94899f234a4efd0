#pragma once
// The control-mesh contract of the method (seed ch. 3.1): closed, connected, oriented,
// manifold triangle mesh with finite coordinates. Everything downstream assumes it.
#include "medialoop/mesh/MeshIO.h"
#include "medialoop/base/TriMesh.h"
#include <map>
#include <string>
#include <vector>

namespace medialoop {

struct MeshStatistics {
    int vertices = 0;
    int edges = 0;
    int faces = 0;
    int genus = 0;
    std::map<int, int> valenceHistogram;  // valence -> number of vertices
    int extraordinaryVertices = 0;        // valence != 6
    double diameter = 0.0;                // bounding-box diagonal D
    double signedVolume = 0.0;
};

struct ValidatedMesh {
    TriMesh mesh;
    MeshStatistics stats;
    std::vector<std::string> warnings;  // repairs made: flipped orientation, dropped unused vertices
};

// Supported input: bounding-box diameter D and every |coordinate| within these bounds (every
// tolerance is relative to D, and D^3 must stay far inside double range), and vertex valences
// up to kMaxValence (the per-patch work of Bfr and the exact evaluator grows with the valence).
inline constexpr double kMinDiameter = 1e-30, kMaxDiameter = 1e30;
inline constexpr int kMaxValence = 64;

// Throws InputError naming the first violated condition with a count and an example: also
// coordinates out of range, coincident vertices, a valence above kMaxValence, zero volume.
ValidatedMesh validateControlMesh(const PolygonSoup& soup);

// readPolygonSoup + validateControlMesh.
ValidatedMesh loadControlMesh(const std::string& path);

// Statistics of a mesh already known to be closed and manifold.
MeshStatistics computeStatistics(const TriMesh& mesh);

// Empty if MESH is a closed, oriented, edge- and vertex-manifold triangle mesh;
// otherwise the first problem found, in the words validateControlMesh uses.
std::string checkClosedManifold(const TriMesh& mesh);

}  // namespace medialoop
