#include "medialoop/medial/SoupDistance.h"
#include "base/CgalTriangleTree.h"
#include "medialoop/base/Errors.h"

#include <CGAL/point_generators_3.h>

#include <tbb/parallel_for.h>

#include <cmath>

namespace medialoop {
namespace {
using cgal::Kernel;
using cgal::toPoint;
using cgal::Triangle;
using Tree = cgal::TriangleTree;

std::vector<Triangle> properTriangles(const MedialSoup& s) {
    std::vector<Triangle> out;
    for (const Tri& t : s.triangles) {
        Triangle tri(toPoint(s.points[std::size_t(t[0])]), toPoint(s.points[std::size_t(t[1])]),
                     toPoint(s.points[std::size_t(t[2])]));
        if (tri.squared_area() > 0) out.push_back(tri);
    }
    return out;
}

// RMS distance from N area samples of FROM to the triangles of TO.
double rmsDistance(const std::vector<Triangle>& from, const std::vector<Triangle>& to, std::size_t n,
                   std::uint32_t seed, const CancelToken* cancel) {
    std::vector<Kernel::Point_3> samples;
    samples.reserve(n);
    // CGAL 5.5 draws the triangle from RANDOM but the point inside it from the default random
    // (Generic_random_point_generator builds its per-triangle generator without a seed), so
    // both are seeded here: the same SEED gives the same samples, run after run.
    CGAL::Random random(seed);
    CGAL::get_default_random() = CGAL::Random(seed ^ 0x9e3779b9u);
    CGAL::Random_points_in_triangles_3<Kernel::Point_3> generator(from, random);
    for (std::size_t i = 0; i < n; ++i, ++generator) samples.push_back(*generator);
    Tree tree(to.cbegin(), to.cend());
    tree.accelerate_distance_queries();
    std::vector<double> d2(n);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1024), [&](const tbb::blocked_range<std::size_t>& r) {
        if (cancel && cancel->cancelled()) return;
        for (std::size_t i = r.begin(); i != r.end(); ++i) d2[i] = tree.squared_distance(samples[i]);
    });
    if (cancel && cancel->cancelled()) throw Cancelled();
    double sum = 0;
    for (double x : d2) sum += x;  // in index order: the same sum serial or parallel
    return std::sqrt(sum / double(n));
}

}  // namespace

ChamferDistance chamferDistance(const MedialSoup& a, const MedialSoup& b, std::size_t samples, std::uint32_t seed,
                                const CancelToken* cancel) {
    if (samples == 0) throw InputError("number of soup samples must be positive");
    const std::vector<Triangle> ta = properTriangles(a), tb = properTriangles(b);
    if (ta.empty() || tb.empty()) throw InputError("a medial-axis soup has no triangle of positive area");
    ChamferDistance c;
    c.samplesA = c.samplesB = samples;
    c.rmsAToB = rmsDistance(ta, tb, samples, seed, cancel);
    c.rmsBToA = rmsDistance(tb, ta, samples, seed + 1, cancel);
    return c;
}

}  // namespace medialoop
