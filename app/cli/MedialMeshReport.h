#pragma once
// What medial-mesh and study mat report of a medial mesh (medial/MedialMesh.h), and its files.
#include "CliCommon.h"
#include "medialoop/base/OutputFolder.h"
#include "medialoop/medial/MedialMesh.h"

#include <string>

namespace medialoop::cli {

// BASE.ma, BASE.ply and BASE.obj (io/MedialMeshIO.h) into the staged folder.
void writeMedialMeshFiles(StagedOutputFolder& staged, const std::string& base, const MedialMesh& mesh);

// Topology, crossings and, for the inner side, the envelope's error at SAMPLE_LEVEL
// (medial/MedialEnvelope.h), as JSON; appends one line naming NAME to TEXT.
nlohmann::json measureMedialMesh(const MedialMesh& mesh, MedialSide side, const LimitSurface& surface, int sampleLevel,
                                 const char* name, std::string& text);

}  // namespace medialoop::cli
