// libFuzzer target: the candidate mesh of `medialoop evaluate` (readCandidateMesh, then the
// scale check and the reconstruction error against a small limit surface, as the command does
// before and after its pipeline). A file with 1e300 coordinates once sent CGAL's area sampler
// into endless recursion; any file must end in InputError or in finite distances.
#include "FuzzSupport.h"

#include "medialoop/mesh/ShapeGenerators.h"
#include "medialoop/sampling/ReconstructionError.h"
#include "medialoop/surface/PatchBvh.h"

#include <cmath>
#include <memory>

namespace {
struct Reference {
    medialoop::TriMesh control = medialoop::makeCuboid(2, 1, 1);
    medialoop::LimitSurface surface{control, medialoop::LimitSurface::Options{}};
    medialoop::PatchBvh bvh{surface, 4};
};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const Reference* ref = new Reference;  // built once: the input is the candidate only
    const std::string path = fuzz::scratchDir() + "/candidate.obj";
    fuzz::writeFile(path, data, size);
    fuzz::expectOnlyInputErrors("evaluate's candidate", [&] {
        const medialoop::TriMesh candidate = medialoop::readCandidateMesh(path);
        medialoop::checkCandidateNear(candidate, ref->control);
        medialoop::ReconstructionErrorOptions o;
        o.candidateSamples = 64;
        o.surfaceLevel = 2;
        const medialoop::ReconstructionError e = medialoop::measureReconstructionError(ref->bvh, nullptr, candidate, o);
        if (!std::isfinite(e.candidateToSurface.hausdorff) || !std::isfinite(e.surfaceToCandidate.hausdorff)) {
            std::fprintf(stderr, "fuzz finding: a distance that is not finite\n");
            std::abort();
        }
    });
    return 0;
}
