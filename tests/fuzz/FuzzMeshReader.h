#pragma once
// The mesh targets: the input becomes a file with the format's extension (the reader picks
// the format by extension and only takes paths), then the reader + validator a user hits.
#include "FuzzSupport.h"
#include "medialoop/mesh/MeshValidation.h"

namespace fuzz {

inline int fuzzMeshFile(const char* extension, const std::uint8_t* data, std::size_t size) {
    const std::string path = scratchDir() + "/input" + extension;
    writeFile(path, data, size);
    expectOnlyInputErrors("loadControlMesh", [&] {
        const medialoop::ValidatedMesh m = medialoop::loadControlMesh(path);
        // A mesh that passed validation must satisfy the contract it promises.
        if (!medialoop::checkClosedManifold(m.mesh).empty() || m.mesh.faces.empty()) {
            std::fprintf(stderr, "fuzz finding: validated mesh is not closed manifold: %s\n",
                         medialoop::checkClosedManifold(m.mesh).c_str());
            std::abort();
        }
    });
    return 0;
}

}  // namespace fuzz
