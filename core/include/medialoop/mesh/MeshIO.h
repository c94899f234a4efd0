#pragma once
// Control-mesh input through CGAL's polygon-soup readers, and atomic mesh output.
#include "medialoop/base/AtomicFile.h"
#include "medialoop/base/TriMesh.h"

#include <string>
#include <vector>

namespace medialoop {

// A mesh as read from disk: arbitrary polygons, not yet validated.
struct PolygonSoup {
    std::vector<Vec3> points;
    std::vector<std::vector<int>> polygons;
};

// Reads OBJ, OFF, PLY (ASCII or binary) or STL. Throws InputError for a missing,
// unreadable, empty or corrupt file. STL vertices are merged by position.
PolygonSoup readPolygonSoup(const std::string& path);

struct ObjWriteOptions {
    const std::vector<Vec3>* normals = nullptr;  // per vertex, optional
    const std::vector<Vec3>* colors = nullptr;   // per vertex RGB in [0,1], optional
    std::string header;                          // written as '#' comment lines
};

// Atomic (base/AtomicFile.h): a failure never leaves a half-written file.
void writeObj(const std::string& path, const TriMesh& mesh, const ObjWriteOptions& opts = {});

// Writes OFF, PLY, STL or OBJ by extension (CGAL writers; OBJ via writeObj).
void writeMesh(const std::string& path, const TriMesh& mesh);

}  // namespace medialoop
