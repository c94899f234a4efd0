#include "medialoop/medial/MedialAxis.h"

namespace medialoop {
namespace {
MedialSoup buildSoup(const Tessellation& foot, const std::vector<MedialSphere>& spheres) {
    MedialSoup s;
    s.points.reserve(spheres.size());
    s.radii.reserve(spheres.size());
    for (const MedialSphere& m : spheres) {
        s.points.push_back(m.centre);
        s.radii.push_back(m.radius);
    }
    for (const Tri& t : foot.triangles) {
        const bool bounded = spheres[t[0]].status != SphereStatus::Unbounded &&
                             spheres[t[1]].status != SphereStatus::Unbounded &&
                             spheres[t[2]].status != SphereStatus::Unbounded;
        if (bounded) s.triangles.push_back(t);
        else ++s.droppedTriangles;
    }
    return s;
}

}  // namespace

MedialAxis buildMedialAxis(const Tessellation& foot, const MedialSpheres& spheres) {
    return {buildSoup(foot, spheres.inner), buildSoup(foot, spheres.outer)};
}

}  // namespace medialoop
