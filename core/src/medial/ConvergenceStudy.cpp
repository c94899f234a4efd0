#include "medialoop/medial/ConvergenceStudy.h"
#include "medialoop/base/Errors.h"
#include "medialoop/medial/RadiusSensitivity.h"
#include "medialoop/surface/PatchBvh.h"

#include <tbb/parallel_for.h>

#include <cmath>

namespace medialoop {

ControlVertexSpheres controlVertexSpheres(const Tessellation& foot, const MedialSpheres& spheres, int controlVertices) {
    if (controlVertices < 0 || std::size_t(controlVertices) > foot.vertices.size() ||
        spheres.inner.size() != foot.vertices.size() || spheres.outer.size() != foot.vertices.size())
        throw InputError("controlVertexSpheres: the spheres do not match the foot points");
    ControlVertexSpheres out;
    out.foot.assign(foot.vertices.begin(), foot.vertices.begin() + controlVertices);
    out.inner.assign(spheres.inner.begin(), spheres.inner.begin() + controlVertices);
    out.outer.assign(spheres.outer.begin(), spheres.outer.begin() + controlVertices);
    return out;
}

ControlVertexSpheres growControlVertexSpheres(const LimitSurface& surface, const PatchBvh& bvh,
                                              const MedialSphereOptions& options, const CancelToken* cancel) {
    const Tessellation t = tessellate(surface, 1, {}, cancel);  // level 1: the control vertices only
    const int n = int(surface.controlMesh().points.size());
    ControlVertexSpheres out;
    out.foot.assign(t.vertices.begin(), t.vertices.begin() + n);
    out.inner.resize(std::size_t(n));
    out.outer.resize(std::size_t(n));
    tbb::parallel_for(0, n, [&](int i) {
        if (cancel && cancel->cancelled()) return;
        out.inner[std::size_t(i)] = growMedialSphere(surface, bvh, out.foot[std::size_t(i)], -1, options);
        out.outer[std::size_t(i)] = growMedialSphere(surface, bvh, out.foot[std::size_t(i)], +1, options);
    });
    if (cancel && cancel->cancelled()) throw Cancelled();
    return out;
}

std::vector<MedialPointDeviation> medialPointDeviations(const ControlVertexSpheres& run, const ControlVertexSpheres& ref) {
    if (run.inner.size() != ref.inner.size() || run.outer.size() != ref.outer.size())
        throw InputError("medialPointDeviations: different control vertex counts");
    std::vector<MedialPointDeviation> out;
    for (int side : {-1, 1}) {
        const auto& a = side < 0 ? run.inner : run.outer;
        const auto& b = side < 0 ? ref.inner : ref.outer;
        for (std::size_t i = 0; i < a.size(); ++i) {
            if (a[i].status == SphereStatus::Unbounded || b[i].status == SphereStatus::Unbounded) continue;
            MedialPointDeviation d;
            d.vertex = int(i);
            d.side = side;
            d.deviation = (a[i].centre - b[i].centre).norm();
            d.radiusGradient = radiusGradient(b[i], ref.foot[i], side);
            d.status = b[i].status;
            out.push_back(d);
        }
    }
    return out;
}

double rmsDeviation(const std::vector<MedialPointDeviation>& d) {
    double s = 0;
    for (const auto& x : d) s += x.deviation * x.deviation;
    return d.empty() ? 0.0 : std::sqrt(s / double(d.size()));
}

}  // namespace medialoop
