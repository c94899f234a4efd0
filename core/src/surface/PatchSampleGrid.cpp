#include "medialoop/surface/PatchSampleGrid.h"
#include "medialoop/base/Parameters.h"
#include "medialoop/base/Errors.h"
#include "medialoop/surface/Tessellation.h"

#include <tbb/parallel_for.h>
#include <unistd.h>

#include <string>

#include <algorithm>
#include <limits>

namespace medialoop {

std::vector<int> startLevelChain(int level) {
    std::vector<int> chain{level};
    for (int L = level; L > 1;) {
        int f = 2;
        while (L % f != 0) ++f;
        L /= f;
        chain.insert(chain.begin(), L);
    }
    return chain;
}

namespace {

// Memory per patch besides its samples: the vectors, the certification bounds and boxes.
constexpr double kBytesPerPatch = 256;

SampleDomain makeDomain(int level) {
    SampleDomain d;
    d.level = level;
    tessellateDomain(level, d.uv, d.triangles);
    d.vertexTriangles.assign(d.uv.size(), {});
    for (int t = 0; t < int(d.triangles.size()); ++t)
        for (int v : d.triangles[t]) d.vertexTriangles[v].push_back(t);
    d.vertexNeighbours.assign(d.uv.size(), {});
    for (std::size_t v = 0; v < d.uv.size(); ++v) {
        auto& n = d.vertexNeighbours[v];
        for (int t : d.vertexTriangles[v])
            for (int w : d.triangles[t])
                if (w != int(v) && std::find(n.begin(), n.end(), w) == n.end()) n.push_back(w);
    }
    return d;
}

// Largest distance of the patch from the linear interpolant of its samples over DOMAIN, at
// the triangles' centroids and edge midpoints.
double probedSag(const LimitSurface& s, int k, const SampleDomain& domain, const std::vector<Vec3>& P) {
    double sag = 0;
    for (const Tri& tri : domain.triangles) {
        const Vec2 ua = domain.uv[tri[0]], ub = domain.uv[tri[1]], uc = domain.uv[tri[2]];
        const Vec3 a = P[tri[0]], b = P[tri[1]], c = P[tri[2]];
        const Vec2 probes[4] = {(ua + ub + uc) / 3, (ua + ub) / 2, (ub + uc) / 2, (uc + ua) / 2};
        const Vec3 lin[4] = {(a + b + c) / 3, (a + b) / 2, (b + c) / 2, (c + a) / 2};
        for (int i = 0; i < 4; ++i) sag = std::max(sag, (s.position(k, probes[i].x(), probes[i].y()) - lin[i]).norm());
    }
    return sag;
}

std::vector<Vec3> samplePositions(const LimitSurface& s, int k, const SampleDomain& domain) {
    std::vector<Vec3> pos(domain.uv.size());
    for (std::size_t i = 0; i < domain.uv.size(); ++i) pos[i] = s.position(k, domain.uv[i].x(), domain.uv[i].y());
    return pos;
}

}  // namespace

PatchSampleGrid buildPatchSampleGrid(const LimitSurface& surface, int level, const ProgressCallback& progress,
                                     const CancelToken* cancel, bool adaptive) {
    checkRange(kStartLevel, level);
    PatchSampleGrid g;
    g.level = level;
    const std::vector<int> chain = adaptive ? startLevelChain(level) : std::vector<int>{level};
    std::vector<SampleDomain> all;
    for (int L : chain) all.push_back(makeDomain(L));
    // The probe level: the coarsest level of the chain with at least 4 segments per edge, where
    // the sag already follows its h^2 law.
    int probe = 0;
    while (probe + 1 < int(chain.size()) && chain[probe] < 4) ++probe;
    const double target = kStartGridSagTarget * surface.diameter();
    const int K = surface.numPatches();
    g.positions.assign(K, {});
    std::vector<int> chosen(K, int(chain.size()) - 1);
    StageProgress stage("start values", K, progress, cancel);
    // Pass 1: each patch's level from a cheap probe (its level-4 samples are kept if chosen).
    std::vector<std::vector<Vec3>> probed(K);
    tbb::parallel_for(0, K, [&](int k) {
        int pick = int(chain.size()) - 1;
        if (pick > 0) {
            // Sag shrinks as the square of the sample spacing: the coarsest level predicted to meet
            // the target. A patch whose sag does not fall with the spacing keeps l'.
            std::vector<Vec3> probePos = samplePositions(surface, k, all[probe]);
            const double s = probedSag(surface, k, all[probe], probePos);
            for (int i = 0; i < pick; ++i) {
                const double ratio = double(chain[probe]) / chain[i];
                if (s * ratio * ratio <= target) {
                    pick = i;
                    break;
                }
            }
            if (pick == probe) probed[k] = std::move(probePos);
        }
        chosen[k] = pick;
    });
    // Before allocating: the grids and the per-patch bounds built on them, against the machine.
    double bytes = 0;
    for (int k = 0; k < K; ++k) bytes += double(all[chosen[k]].uv.size()) * sizeof(Vec3) + kBytesPerPatch;
    const double machine = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGESIZE));
    if (machine > 0 && bytes > machine)
        throw InputError("start-value grids need about " + std::to_string(long(bytes / (1 << 20))) + " MiB, more than this machine's " +
                         std::to_string(long(machine / (1 << 20))) + " MiB: lower the start-value level l' or decimate the mesh");
    // Pass 2: the samples.
    tbb::parallel_for(0, K, [&](int k) {
        g.positions[k] = probed[k].empty() ? samplePositions(surface, k, all[chosen[k]]) : std::move(probed[k]);
        stage.step();
    });
    stage.finish();
    // Keep only the domains in use.
    std::vector<int> remap(chain.size(), -1);
    for (int c : chosen) remap[c] = 0;
    for (std::size_t i = 0; i < chain.size(); ++i)
        if (remap[i] == 0) remap[i] = int(g.domains.size()), g.domains.push_back(std::move(all[i]));
    g.patchDomain.resize(K);
    for (int k = 0; k < K; ++k) g.patchDomain[k] = remap[chosen[k]];
    return g;
}

int PatchSampleGrid::nearestSample(int patch, const Vec3& q) const {
    const auto& pos = positions[patch];
    int best = 0;
    double bestD = std::numeric_limits<double>::infinity();
    for (int i = 0; i < int(pos.size()); ++i) {
        double d = (pos[i] - q).squaredNorm();
        if (d < bestD) {
            bestD = d;
            best = i;
        }
    }
    return best;
}

}  // namespace medialoop
