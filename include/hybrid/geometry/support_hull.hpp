#pragma once
// The support polygon as a polygon, with Boost.Geometry: the convex hull of the
// grounded feet, which the plan viewer draws. Deciding balance needs no hull
// (support_polygon.hpp), so only what draws the polygon pays for Boost.Geometry.
#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <hybrid/error.hpp>
#include <hybrid/geometry/support_polygon.hpp>

// Boost 1.74's Boost.Math (pulled in by Boost.Geometry) includes a header that Boost
// itself deprecated; silence that note for these includes only.
#ifndef BOOST_ALLOW_DEPRECATED_HEADERS
#define BOOST_ALLOW_DEPRECATED_HEADERS
#define HYBRID_GEOMETRY_ALLOWED_DEPRECATED_HEADERS
#endif
// Only the algorithm, the three geometry models and the cartesian hull and side strategies:
// <boost/geometry.hpp> would add a third to the compile time of every user.
#include <boost/container/static_vector.hpp>
#include <boost/geometry/algorithms/convex_hull.hpp>
#include <boost/geometry/geometries/multi_point.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/ring.hpp>
#include <boost/geometry/strategies/agnostic/hull_graham_andrew.hpp>
#include <boost/geometry/strategies/cartesian/side_by_triangle.hpp>
#ifdef HYBRID_GEOMETRY_ALLOWED_DEPRECATED_HEADERS
#undef BOOST_ALLOW_DEPRECATED_HEADERS
#undef HYBRID_GEOMETRY_ALLOWED_DEPRECATED_HEADERS
#endif

namespace hybrid::geometry {

namespace detail {
// Fixed-capacity storage for Boost.Geometry's point ranges, so the geometries below do
// not allocate. (The hull strategy itself, graham_andrew, still keeps std::vectors.)
template <typename T, typename Allocator>
using support_storage = boost::container::static_vector<T, max_support_points + 1>;

using support_point = boost::geometry::model::d2::point_xy<double>;
using support_points = boost::geometry::model::multi_point<support_point, support_storage>;
using support_ring = boost::geometry::model::ring<support_point, true, true, support_storage>;
} // namespace detail

/// The convex hull of `feet` (Boost.Geometry `convex_hull`): its corners in
/// clockwise order, without the closing point; what the support polygon is
/// drawn as. More than `max_support_points` feet is a `hybrid::usage_error`.
inline std::vector<std::array<double, 2>> support_hull(std::span<const std::array<double, 2>> feet) {
    if (feet.size() > max_support_points)
        throw hybrid::usage_error("support_hull: " + std::to_string(feet.size()) + " points, at most " +
                                  std::to_string(max_support_points));
    detail::support_points points;
    for (const auto& f : feet) points.emplace_back(f[0], f[1]);
    detail::support_ring hull;
    boost::geometry::convex_hull(points, hull);
    std::vector<std::array<double, 2>> out;
    for (std::size_t i = 0; i + 1 < hull.size(); ++i) // the ring is closed: its last point is its first
        out.push_back({hull[i].x(), hull[i].y()});
    return out;
}

} // namespace hybrid::geometry
