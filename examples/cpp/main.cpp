// Loads a control mesh, computes its medial axis at foot-point level l = 4 and prints the lfs at
// a few points of the limit surface: the installed package's smallest complete use.
//   medial_axis_example MESH
#include <medialoop/base/Errors.h>
#include <medialoop/pipeline/Pipeline.h>

#include <cstdio>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s MESH\n", argv[0]);
        return 2;
    }
    medialoop::PipelineParams params;
    params.meshPath = argv[1];
    params.level = 4;
    params.computeSampling = false;  // the medial axis and lfs only
    params.useCache = false;
    auto r = medialoop::runPipeline(params, nullptr, {}, nullptr);
    if (!r->error.empty()) {
        std::fprintf(stderr, "error: %s\n", r->error.c_str());
        return 2;
    }
    std::printf("%s: %zu foot points, %zu inner and %zu outer MA triangles, D = %.6g\n", argv[1],
                r->foot->vertices.size(), r->axis->inner.triangles.size(), r->axis->outer.triangles.size(),
                r->surface->diameter());
    // lfs at the limit points of the first control vertices (foot point i is control vertex i's).
    for (int i = 0; i < 5; ++i) {
        const medialoop::Vec3 p = r->foot->vertices[std::size_t(i)].geom.p;
        std::printf("lfs(%.6f, %.6f, %.6f) = %.9g\n", p.x(), p.y(), p.z(), r->lfs->lfs(p));
    }
    return 0;
}
