#pragma once
// The medial mesh's files (issue 25), each written atomically:
//  .ma   Q-MAT's layout, read by Q-MAT and its successors: "nv ne nf", then "v x y z r",
//        "e i j" (every edge) and "f i j k" lines, indices from 0;
//  .ply  ASCII, vertex x y z radius foot status, faces, and the edges in no triangle;
//  .obj  for viewers: the triangles.
#include "medialoop/medial/MedialMesh.h"

#include <string>

namespace medialoop {

void writeMedialMeshMa(const std::string& path, const MedialMesh& mesh);
// A .ma file in that layout (another tool's output, e.g. Q-MAT's): throws InputError naming the
// first problem (counts, a line's tag or numbers, an index out of range, a radius <= 0). Its
// vertices have no foot point (-1); edges and triangles come sorted; an edge of a triangle
// missing from the "e" lines is added.
MedialMesh readMedialMeshMa(const std::string& path);
void writeMedialMeshPly(const std::string& path, const MedialMesh& mesh);
void writeMedialMeshObj(const std::string& path, const MedialMesh& mesh);

}  // namespace medialoop
