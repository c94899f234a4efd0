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
void writeMedialMeshPly(const std::string& path, const MedialMesh& mesh);
void writeMedialMeshObj(const std::string& path, const MedialMesh& mesh);

}  // namespace medialoop
