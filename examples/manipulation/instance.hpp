#pragma once
// The robotic-manipulation benchmark domain's instance data
// (docs/domains/manipulation.md): plain values, no planner types.
#include <algorithm>
#include <array>
#include <compare>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace manipulation {

/// A table cell; `0 <= x < width`, `0 <= y < height`.
struct cell {
    int x = 0, y = 0;
    auto operator<=>(const cell&) const = default;
};

struct robot {
    Eigen::Vector3d shoulder; ///< metres
    cell ee;                  ///< initial end-effector cell
};

/// A rod covers two 4-neighbour cells; it is carried by both robots and only translates.
struct rod {
    std::array<cell, 2> cells; ///< initial cells; the first is the rod's position
    std::array<cell, 2> goal;  ///< `cells` shifted by one offset
};

/// A capsule in metres: the segment p–q and a radius.
struct obstacle {
    Eigen::Vector3d p, q;
    double radius = 0;
};

/// Lengths in metres.
struct geometry {
    double cell = 0.1;         ///< side of a table cell
    double work_height = 0.05; ///< height of the end effector and of a carried rod
    double upper_arm = 0.8;
    double forearm = 0.8;
    double link_radius = 0.04; ///< radius of each arm link's capsule
    double rod_radius = 0.02;
};

struct instance {
    std::string name;
    int width = 0, height = 0;
    std::vector<cell> blocked; ///< boxes on the table: no end effector and no rod there
    std::array<robot, 2> robots;
    std::vector<rod> rods;
    std::vector<obstacle> obstacles;
    int horizon = 0; ///< the makespan of the plans asked for
    geometry geo;

    bool inside(cell c) const { return 0 <= c.x && c.x < width && 0 <= c.y && c.y < height; }
    bool is_blocked(cell c) const { return std::find(blocked.begin(), blocked.end(), c) != blocked.end(); }
    int cells() const { return width * height; }
    /// x-major: `index = x·height + y`, so increasing indices list the cells in
    /// lexicographic order of (x, y), as the truth tables in tests/data/reference/tables do.
    int index(cell c) const { return c.x * height + c.y; }
    cell cell_at(int index) const { return {index / height, index % height}; }
    /// The world point of a cell: (x·cell, y·cell, work_height).
    Eigen::Vector3d point(cell c) const { return {c.x * geo.cell, c.y * geo.cell, geo.work_height}; }
};

} // namespace manipulation
