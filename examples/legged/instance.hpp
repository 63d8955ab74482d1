#pragma once
// The legged-locomotion benchmark domain's instance data (docs/domains/legged.md):
// plain values, no planner types.
#include <algorithm>
#include <array>
#include <compare>
#include <string>
#include <vector>

namespace legged {

/// A grid cell; `0 <= x < width`, `0 <= y < height`.
struct cell {
    int x = 0, y = 0;
    auto operator<=>(const cell&) const = default;
};

/// In cell units (one cell = 1.0).
struct geometry {
    double body_height = 1.5; ///< height of the CM above the ground
    double leg_length = 3.0;  ///< greatest CM-to-foot distance
};

struct instance {
    std::string name;
    int width = 0, height = 0;
    std::vector<cell> blocked; ///< cells that can never hold a leg (the CM may be above one)
    std::array<cell, 4> legs;  ///< initial leg cells, legs 0..3, all grounded
    cell cm;                   ///< initial CM cell
    cell goal;                 ///< the CM's cell in the last state
    int horizon = 0;           ///< the makespan of the plans asked for
    geometry geo;

    bool inside(cell c) const { return 0 <= c.x && c.x < width && 0 <= c.y && c.y < height; }
    bool is_blocked(cell c) const { return std::find(blocked.begin(), blocked.end(), c) != blocked.end(); }
    int cells() const { return width * height; }
    /// x-major: `index = x·height + y`, so increasing indices list the cells in
    /// lexicographic order of (x, y), as the truth tables in tests/data/reference/tables do.
    int index(cell c) const { return c.x * height + c.y; }
    cell cell_at(int index) const { return {index / height, index % height}; }
};

} // namespace legged
