#include "mesh/LoopTopology.h"
#include "medialoop/base/Errors.h"

#include <opensubdiv/far/topologyDescriptor.h>

namespace medialoop {

std::unique_ptr<OpenSubdiv::Far::TopologyRefiner> makeLoopRefiner(const TriMesh& m) {
    using namespace OpenSubdiv;
    std::vector<int> vertsPerFace(m.faces.size(), 3);
    std::vector<int> indices;
    indices.reserve(m.faces.size() * 3);
    for (const Tri& f : m.faces) indices.insert(indices.end(), f.begin(), f.end());
    Far::TopologyDescriptor desc;
    desc.numVertices = int(m.points.size());
    desc.numFaces = int(m.faces.size());
    desc.numVertsPerFace = vertsPerFace.data();
    desc.vertIndicesPerFace = indices.data();
    Sdc::Options sdc;
    sdc.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);
    sdc.SetCreasingMethod(Sdc::Options::CREASE_UNIFORM);
    using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
    std::unique_ptr<Far::TopologyRefiner> r(Factory::Create(desc, Factory::Options(Sdc::SCHEME_LOOP, sdc)));
    if (!r) throw InputError("OpenSubdiv rejected the control mesh topology");
    return r;
}

}  // namespace medialoop
