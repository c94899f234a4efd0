#pragma once
// Internal: the OpenSubdiv Loop topology of a closed triangle mesh, shared by the limit
// surface and Loop refinement so that both see the same scheme options.
#include "medialoop/base/TriMesh.h"

#include <opensubdiv/far/topologyRefiner.h>

#include <memory>

namespace medialoop {

std::unique_ptr<OpenSubdiv::Far::TopologyRefiner> makeLoopRefiner(const TriMesh& mesh);

}  // namespace medialoop
