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

/// A closed half-plane whose boundary passes through the CM, as its inward
/// normal: cell q lies in it when normal·(q − cm) >= 0.
struct half_plane {
    int nx = 0, ny = 0;
    bool contains(cell cm, cell q) const { return nx * (q.x - cm.x) + ny * (q.y - cm.y) >= 0; }
};

/// Requires: !balanced(grounded_legs, cm). A closed half-plane through the CM
/// that holds every grounded leg — the reason the CM is not strictly inside
/// their hull — chosen among those that hold the most cells of the grid.
/// One exists: when the CM is not strictly inside, a line through it leaves
/// every leg on one closed side, and it can be turned about the CM until it
/// meets a leg's cell (or, when no leg differs from the CM, be any line); so
/// the lines through the CM and a leg, and the axis and diagonal lines (the
/// grid's own, which hold the most cells), are the candidates.
inline half_plane failing_half_plane(const instance& in, std::span<const cell> grounded_legs, cell cm) {
    std::array<half_plane, 8 + 2 * hybrid::geometry::max_support_points> candidates{};
    std::size_t n = 0;
    for (int nx = -1; nx <= 1; ++nx)
        for (int ny = -1; ny <= 1; ++ny)
            if (nx || ny) candidates[n++] = {nx, ny};
    for (const cell& f : grounded_legs) {
        const int dx = f.x - cm.x, dy = f.y - cm.y;
        if (dx || dy) {
            candidates[n++] = {-dy, dx};
            candidates[n++] = {dy, -dx};
        }
    }
    half_plane best{};
    int best_cells = -1;
    for (std::size_t k = 0; k < n; ++k) {
        const half_plane& h = candidates[k];
        bool holds_legs = true;
        for (const cell& f : grounded_legs) holds_legs = holds_legs && h.contains(cm, f);
        if (!holds_legs) continue;
        int cells = 0;
        for (int i = 0; i < in.cells(); ++i) cells += h.contains(cm, in.cell_at(i));
        if (cells > best_cells) {
            best = h;
            best_cells = cells;
        }
    }
    if (best_cells < 0) throw hybrid::usage_error("legged::failing_half_plane: the CM is balanced");
    return best;
}

} // namespace legged
