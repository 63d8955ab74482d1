#pragma once
// Strict support-polygon test: does a point lie strictly inside the convex hull of a
// set of 2-D points (the grounded feet)? The legged domain's L_bal
// (docs/domains/legged.md). Decided without building the hull: the point is strictly
// inside exactly when no closed half-plane whose boundary passes through it holds every
// foot. That takes a few dot products on the stack, where a hull (support_hull.hpp,
// for drawing) takes Boost.Geometry, an allocation and a sort.
#include <array>
#include <cstddef>
#include <span>
#include <string>

#include <hybrid/error.hpp>

namespace hybrid::geometry {

/// Most feet a support polygon may have.
inline constexpr std::size_t max_support_points = 16;

/// Whether `point` lies strictly inside the convex hull of `feet` (the boundary does
/// not count). A hull without interior — fewer than three points, or all of them
/// collinear (duplicates included) — contains nothing, so the answer is false. More
/// than `max_support_points` feet is a `hybrid::usage_error`.
///
/// With v_i = foot_i − point: the point is strictly inside iff the v_i lie in no closed
/// half-plane {v : n·v >= 0}. When they lie in one, its normal n can be turned until its
/// boundary meets a nonzero v_i, so the normals perpendicular to the v_i are the only
/// candidates (and all v_i zero lie in every half-plane). The products are exact for
/// integer coordinates below 2^25 in magnitude, as the legged grid's are.
inline bool strictly_inside_support(std::span<const std::array<double, 2>> feet, std::array<double, 2> point) {
    if (feet.size() > max_support_points)
        throw hybrid::usage_error("strictly_inside_support: " + std::to_string(feet.size()) + " points, at most " +
                                  std::to_string(max_support_points));
    std::array<std::array<double, 2>, max_support_points> v{};
    for (std::size_t i = 0; i < feet.size(); ++i) v[i] = {feet[i][0] - point[0], feet[i][1] - point[1]};
    const auto holds_all = [&](double nx, double ny) {
        for (std::size_t j = 0; j < feet.size(); ++j)
            if (nx * v[j][0] + ny * v[j][1] < 0) return false;
        return true;
    };
    bool any_nonzero = false;
    for (std::size_t i = 0; i < feet.size(); ++i) {
        if (v[i][0] == 0 && v[i][1] == 0) continue;
        any_nonzero = true;
        if (holds_all(-v[i][1], v[i][0]) || holds_all(v[i][1], -v[i][0])) return false;
    }
    return any_nonzero;
}

} // namespace hybrid::geometry
