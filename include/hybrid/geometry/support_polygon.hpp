#pragma once
// Strict support-polygon test with Boost.Geometry: is a point strictly inside the
// convex hull of a set of 2-D points (the grounded feet)? Used by the legged domain's
// L_bal (docs/domains/legged.md); the hull itself is what the plan viewer draws.
#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <hybrid/error.hpp>

// Boost 1.74's Boost.Math (pulled in by Boost.Geometry) includes a header that Boost
// itself deprecated; silence that note for these includes only.
#ifndef BOOST_ALLOW_DEPRECATED_HEADERS
#define BOOST_ALLOW_DEPRECATED_HEADERS
#define HYBRID_GEOMETRY_ALLOWED_DEPRECATED_HEADERS
#endif
// Only the two algorithms, the three geometry models and the cartesian hull strategy:
// <boost/geometry.hpp> would add a third to the compile time of every user.
#include <boost/container/static_vector.hpp>
#include <boost/geometry/algorithms/convex_hull.hpp>
#include <boost/geometry/algorithms/within.hpp>
#include <boost/geometry/geometries/multi_point.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/ring.hpp>
#include <boost/geometry/strategies/agnostic/hull_graham_andrew.hpp>
#ifdef HYBRID_GEOMETRY_ALLOWED_DEPRECATED_HEADERS
#undef BOOST_ALLOW_DEPRECATED_HEADERS
#undef HYBRID_GEOMETRY_ALLOWED_DEPRECATED_HEADERS
#endif

namespace hybrid::geometry {

/// Most feet a support polygon may have (the input is copied into fixed storage).
inline constexpr std::size_t max_support_points = 16;

namespace detail {
// Fixed-capacity storage for Boost.Geometry's point ranges, so the geometries below do
// not allocate. (The hull strategy itself, graham_andrew, still keeps std::vectors.)
template <typename T, typename Allocator>
using support_storage = boost::container::static_vector<T, max_support_points + 1>;

using support_point = boost::geometry::model::d2::point_xy<double>;
using support_points = boost::geometry::model::multi_point<support_point, support_storage>;
using support_ring = boost::geometry::model::ring<support_point, true, true, support_storage>;

// Twice the signed area of the triangle (o, a, b); exact for small integer coordinates.
inline double cross(const std::array<double, 2>& o, const std::array<double, 2>& a, const std::array<double, 2>& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}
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

/// Whether `point` lies strictly inside the convex hull of `feet`: Boost.Geometry
/// `convex_hull`, then `within` (the boundary does not count). A hull without interior —
/// fewer than three points, or all of them collinear (duplicates included) — contains
/// nothing, so the answer is false. More than `max_support_points` feet is a
/// `hybrid::usage_error`.
inline bool strictly_inside_support(std::span<const std::array<double, 2>> feet, std::array<double, 2> point) {
    if (feet.size() > max_support_points)
        throw hybrid::usage_error("strictly_inside_support: " + std::to_string(feet.size()) + " points, at most " +
                                  std::to_string(max_support_points));
    if (feet.size() < 3) return false;
    // Boost.Geometry's hull of collinear points is a degenerate ring whose `within`
    // answer is not what "no interior" means, so decide that case here, exactly.
    bool has_interior = false;
    for (std::size_t i = 1; i < feet.size() && !has_interior; ++i)
        for (std::size_t j = i + 1; j < feet.size() && !has_interior; ++j)
            has_interior = detail::cross(feet[0], feet[i], feet[j]) != 0.0;
    if (!has_interior) return false;

    detail::support_points points;
    for (const auto& f : feet) points.emplace_back(f[0], f[1]);
    detail::support_ring hull;
    boost::geometry::convex_hull(points, hull);
    return boost::geometry::within(detail::support_point(point[0], point[1]), hull);
}

} // namespace hybrid::geometry
