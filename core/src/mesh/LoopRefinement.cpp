#include "medialoop/mesh/ControlMeshOps.h"
#include "medialoop/base/Parameters.h"
#include "medialoop/base/Errors.h"
#include "mesh/LoopTopology.h"

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>

#include <memory>

namespace medialoop {
namespace {
using namespace OpenSubdiv;

// Vertex primvar with the interface Far::PrimvarRefiner expects.
struct Point3 {
    double x = 0, y = 0, z = 0;
    void Clear() { x = y = z = 0; }
    void AddWithWeight(const Point3& p, double w) {
        x += w * p.x;
        y += w * p.y;
        z += w * p.z;
    }
};
}  // namespace

TriMesh loopRefine(const TriMesh& control, int times) {
    checkRange(kRefineTimes, times);
    if (times == 0) return control;
    std::unique_ptr<Far::TopologyRefiner> refiner = makeLoopRefiner(control);
    refiner->RefineUniform(Far::TopologyRefiner::UniformOptions(times));

    std::vector<Point3> buffer(refiner->GetNumVerticesTotal());
    for (std::size_t i = 0; i < control.points.size(); ++i)
        buffer[i] = {control.points[i].x(), control.points[i].y(), control.points[i].z()};
    // Double-precision weights: Far::PrimvarRefiner's float weights would move extraordinary
    // vertices by ~1e-8 D and so change the limit surface.
    Far::PrimvarRefinerReal<double> primvar(*refiner);
    Point3* src = buffer.data();
    for (int level = 1; level <= times; ++level) {
        Point3* dst = src + refiner->GetLevel(level - 1).GetNumVertices();
        primvar.Interpolate(level, src, dst);
        src = dst;
    }
    const Far::TopologyLevel& last = refiner->GetLevel(times);
    TriMesh out;
    out.points.reserve(last.GetNumVertices());
    for (int i = 0; i < last.GetNumVertices(); ++i) out.points.emplace_back(src[i].x, src[i].y, src[i].z);
    for (int f = 0; f < last.GetNumFaces(); ++f) {
        Far::ConstIndexArray fv = last.GetFaceVertices(f);
        out.faces.push_back({fv[0], fv[1], fv[2]});
    }
    return out;
}

}  // namespace medialoop
