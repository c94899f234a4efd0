#include "medialoop/medial/SphereStatistics.h"
#include "medialoop/mesh/ExtraordinaryVertices.h"

namespace medialoop {

StatusByValence statusByCornerValence(const LimitSurface& surface, const Tessellation& foot,
                                      const std::vector<MedialSphere>& spheres) {
    StatusByValence out;
    for (std::size_t i = 0; i < foot.vertices.size() && i < spheres.size(); ++i) {
        const SurfaceSample& x = foot.vertices[i];
        const PatchInfo& info = surface.patch(x.patch);
        const double w[3] = {1 - x.u - x.v, x.u, x.v};
        // On an edge midpoint two corners weigh 1/2: the singular one, else the first, wins.
        int valence = 6;
        double best = 0.5;
        bool bestSingular = false;
        for (int c = 0; c < 3; ++c) {
            if (!info.cornerExtraordinary[c] || w[c] < best) continue;
            const bool singular = !loopEigenstructure(info.cornerValence[c]).boundedCurvature;
            if (w[c] > best || valence == 6 || (singular && !bestSingular)) {
                valence = info.cornerValence[c];
                best = w[c];
                bestSingular = singular;
            }
        }
        StatusCounts& counts = valence == 6 ? out.awayFromEvs : out.nearEvOfValence[valence];
        ++counts[std::size_t(spheres[i].status)];
    }
    return out;
}

}  // namespace medialoop
