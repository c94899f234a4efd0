// libFuzzer target: the .ma reader (io/MedialMeshIO.h readMedialMeshMa), which study mat --qmat
// runs on another program's output. InputError is the expected outcome of a bad file; a mesh it
// returns must be one the rest of core can take: indices in range, edges and triangles sorted
// and without repeated vertices, every triangle's edges listed, radii positive and finite.
#include "FuzzSupport.h"
#include "medialoop/io/MedialMeshIO.h"

#include <algorithm>
#include <cmath>
#include <set>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string path = fuzz::scratchDir() + "/input.ma";
    fuzz::writeFile(path, data, size);
    fuzz::expectOnlyInputErrors("readMedialMeshMa", [&] {
        const medialoop::MedialMesh m = medialoop::readMedialMeshMa(path);
        const int n = int(m.centres.size());
        bool ok = m.radii.size() == m.centres.size() && m.foot.size() == m.centres.size() && m.status.size() == m.centres.size();
        for (double r : m.radii) ok = ok && r > 0 && std::isfinite(r);
        std::set<std::array<int, 2>> edges(m.edges.begin(), m.edges.end());
        ok = ok && edges.size() == m.edges.size() && std::is_sorted(m.edges.begin(), m.edges.end());
        for (const auto& e : m.edges) ok = ok && e[0] >= 0 && e[0] < e[1] && e[1] < n;
        ok = ok && std::is_sorted(m.triangles.begin(), m.triangles.end());
        for (const auto& t : m.triangles) {
            ok = ok && t[0] >= 0 && t[0] < t[1] && t[1] < t[2] && t[2] < n;
            ok = ok && edges.count({t[0], t[1]}) && edges.count({t[0], t[2]}) && edges.count({t[1], t[2]});
        }
        if (!ok) {
            std::fprintf(stderr, "fuzz finding: readMedialMeshMa returned an inconsistent mesh\n");
            std::abort();
        }
    });
    return 0;
}
