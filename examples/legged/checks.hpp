#pragma once
// The legged domain's two low-level checks (docs/domains/legged.md).
#include <array>
#include <cstddef>
#include <span>

#include <hybrid/error.hpp>
#include <hybrid/geometry/support_polygon.hpp>

#include "instance.hpp"

namespace legged {

/// L_leg: the grounded leg at `leg` reaches the ground point (x, y, 0) from the CM point
/// (cx, cy, body_height): their 3-D distance is at most leg_length. Compared squared, which
/// is exact for the defaults (dx² + dy² + 2.25 <= 9).
inline bool leg_in_reach(const geometry& geo, cell leg, cell cm) {
    const double dx = leg.x - cm.x, dy = leg.y - cm.y, dz = geo.body_height;
    return dx * dx + dy * dy + dz * dz <= geo.leg_length * geo.leg_length;
}

/// L_bal: the CM's 2-D point lies strictly inside the convex hull of the grounded legs'
/// cells (boundary excluded; fewer than three, or collinear, legs never balance).
inline bool balanced(std::span<const cell> grounded_legs, cell cm) {
    std::array<std::array<double, 2>, hybrid::geometry::max_support_points> feet{};
    if (grounded_legs.size() > feet.size())
        throw hybrid::usage_error("legged::balanced: more legs than a support polygon may have");
    for (std::size_t i = 0; i < grounded_legs.size(); ++i)
        feet[i] = {double(grounded_legs[i].x), double(grounded_legs[i].y)};
    return hybrid::geometry::strictly_inside_support(std::span(feet.data(), grounded_legs.size()),
                                                     {double(cm.x), double(cm.y)});
}

} // namespace legged
