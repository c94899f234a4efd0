#include "medialoop/medial/SoupDistance.h"
#include "base/CgalTriangleTree.h"
#include "medialoop/base/Errors.h"

#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/hilbert_sort.h>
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

// N area samples of a soup's triangles. CGAL 5.5 draws the triangle from RANDOM but the point
// inside it from the default random (Generic_random_point_generator builds its per-triangle
// generator without a seed), so both are seeded here: the same SEED gives the same samples.
std::vector<Kernel::Point_3> areaSamples(const std::vector<Triangle>& from, std::size_t n, std::uint32_t seed) {
    std::vector<Kernel::Point_3> samples;
    samples.reserve(n);
    CGAL::Random random(seed);
    CGAL::get_default_random() = CGAL::Random(seed ^ 0x9e3779b9u);
    CGAL::Random_points_in_triangles_3<Kernel::Point_3> generator(from, random);
    for (std::size_t i = 0; i < n; ++i, ++generator) samples.push_back(*generator);
    return samples;
}

std::unique_ptr<Tree> distanceTree(const std::vector<Triangle>& triangles) {
    auto tree = std::make_unique<Tree>(triangles.cbegin(), triangles.cend());
    tree->accelerate_distance_queries();
    return tree;
}

// The samples in CGAL's Hilbert order (deterministic, unlike spatial_sort's random rounds).
std::vector<std::size_t> hilbertOrder(const std::vector<Kernel::Point_3>& samples) {
    using Map = CGAL::Pointer_property_map<Kernel::Point_3>::const_type;
    using Traits = CGAL::Spatial_sort_traits_adapter_3<Kernel, Map>;
    std::vector<std::size_t> order(samples.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    CGAL::hilbert_sort(order.begin(), order.end(), Traits(CGAL::make_property_map(samples)));
    return order;
}

// RMS distance from SAMPLES to the triangles of TREE. The samples go in Hilbert order, each
// query seeded by its predecessor's closest point (a near one: the traversal then prunes most
// of the tree at once) within fixed chunks, so that the result does not depend on the threads.
double rmsDistance(const std::vector<Kernel::Point_3>& samples, const Tree& tree, const CancelToken* cancel) {
    const std::size_t n = samples.size();
    const std::vector<std::size_t> order = hilbertOrder(samples);
    std::vector<double> d2(n);
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, n, 4096),
        [&](const tbb::blocked_range<std::size_t>& r) {
            if (cancel && cancel->cancelled()) return;
            Kernel::Point_3 hint = tree.closest_point(samples[order[r.begin()]]);
            for (std::size_t j = r.begin(); j != r.end(); ++j) {
                const Kernel::Point_3& q = samples[order[j]];
                hint = tree.closest_point(q, hint);
                d2[order[j]] = CGAL::squared_distance(q, hint);
            }
        },
        tbb::simple_partitioner());
    if (cancel && cancel->cancelled()) throw Cancelled();
    double sum = 0;
    for (double x : d2) sum += x;  // in index order: the same sum serial or parallel
    return std::sqrt(sum / double(n));
}

std::vector<Triangle> checkedTriangles(const MedialSoup& s) {
    std::vector<Triangle> t = properTriangles(s);
    if (t.empty()) throw InputError("a medial-axis soup has no triangle of positive area");
    return t;
}

}  // namespace

struct ChamferReference::Impl {
    std::vector<Triangle> triangles;
    std::unique_ptr<Tree> tree;
    std::vector<Kernel::Point_3> samples;
};

ChamferReference::ChamferReference(const MedialSoup& reference, std::size_t samples, std::uint32_t seed,
                                   const CancelToken* cancel)
    : impl_(std::make_unique<Impl>()) {
    if (samples == 0) throw InputError("number of soup samples must be positive");
    impl_->triangles = checkedTriangles(reference);
    impl_->samples = areaSamples(impl_->triangles, samples, seed);
    if (cancel && cancel->cancelled()) throw Cancelled();
    impl_->tree = distanceTree(impl_->triangles);
}

ChamferReference::~ChamferReference() = default;

ChamferDistance ChamferReference::distanceTo(const MedialSoup& a, std::uint32_t seed, const CancelToken* cancel) const {
    const std::vector<Triangle> ta = checkedTriangles(a);
    const std::size_t n = impl_->samples.size();
    ChamferDistance c;
    c.samplesA = c.samplesB = n;
    c.rmsAToB = rmsDistance(areaSamples(ta, n, seed), *impl_->tree, cancel);
    c.rmsBToA = rmsDistance(impl_->samples, *distanceTree(ta), cancel);
    return c;
}

ChamferDistance chamferDistance(const MedialSoup& a, const MedialSoup& b, std::size_t samples, std::uint32_t seed,
                                const CancelToken* cancel) {
    if (samples == 0) throw InputError("number of soup samples must be positive");
    checkedTriangles(a);
    return ChamferReference(b, samples, seed + 1, cancel).distanceTo(a, seed, cancel);
}

}  // namespace medialoop
