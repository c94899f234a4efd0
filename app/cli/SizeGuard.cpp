#include "SizeGuard.h"
#include "CliCommon.h"
#include "medialoop/base/Errors.h"
#include "medialoop/base/Parameters.h"
#include "medialoop/mesh/MeshValidation.h"
#include "medialoop/sampling/EpsSizeEstimate.h"
#include "medialoop/surface/Tessellation.h"

#include <cstdio>

namespace medialoop::cli {

static std::string approximately(double n) {
    char text[32];
    std::snprintf(text, sizeof text, n < 1e6 ? "%.0f" : "%.2g", n);
    return text;
}

void checkCountLimit(const std::string& flag, const std::string& value, double count, const char* what, bool force) {
    if (force || count <= kEpsTriangleLimit) return;
    throw InputError(flag + " " + value + " would need ~" + approximately(count) + " " + what +
                     " (limit " + approximately(kEpsTriangleLimit) + "); use --force to run anyway");
}

void checkFootLevelSize(const std::string& meshPath, const std::string& flag, int level, bool force) {
    if (force) return;
    const TriMesh m = loadControlMesh(meshPath).mesh;
    checkCountLimit(flag, std::to_string(level), uniformTessellationVertices(double(m.points.size()), double(m.faces.size()), level),
                    "foot points", force);
}

double checkEpsSamplingSize(const PipelineResult& r, double eps, bool force) {
    EpsSamplingOptions o;
    o.eps = eps;
    o.criterion = r.params.criterion;
    o.tolExp = r.params.tolExp;
    o.singularRadius = r.params.delta * r.surface->diameter();
    const double estimate = estimateEpsTriangles(*r.surface, *r.lfs, o, &interruptToken());
    checkCountLimit("--eps", formatNumber(eps), estimate, "triangles", force);
    return estimate;
}

}  // namespace medialoop::cli
