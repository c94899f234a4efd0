#pragma once
// Internal: the one CGAL kernel core uses, conversions from Eigen, and a kd-tree over indices
// into a flat point array (for nearest-sample and nearest-vertex queries). Header-only, so
// only the layers that link CGAL (privately) include it; no public header does.
#include "medialoop/base/TriMesh.h"

#include <CGAL/Euclidean_distance.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>

#include <vector>

namespace medialoop::cgal {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;

inline Point toPoint(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
inline Vec3 toVec3(const Point& p) { return {p.x(), p.y(), p.z()}; }

// Kd-tree keys are indices; their positions are looked up in POINTS.
struct IndexedPointMap {
    using key_type = std::size_t;
    using value_type = Point;
    using reference = const Point&;
    using category = boost::readable_property_map_tag;
    const std::vector<Point>* points = nullptr;
    friend reference get(const IndexedPointMap& m, std::size_t i) { return (*m.points)[i]; }
};
using IndexedTraits = CGAL::Search_traits_adapter<std::size_t, IndexedPointMap, CGAL::Search_traits_3<Kernel>>;
using IndexedDistance =
    CGAL::Distance_adapter<std::size_t, IndexedPointMap, CGAL::Euclidean_distance<CGAL::Search_traits_3<Kernel>>>;
using IndexedSearch = CGAL::Orthogonal_k_neighbor_search<IndexedTraits, IndexedDistance>;
using IndexedTree = IndexedSearch::Tree;

}  // namespace medialoop::cgal
