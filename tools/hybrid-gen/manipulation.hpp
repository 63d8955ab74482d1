#pragma once
// A random manipulation instance (docs/domains/manipulation.md): blocked cells, two
// arms on the table's sides, rods with a translated goal, capsule obstacles (posts
// and bars). Lengths are drawn in whole millimetres, so that the file holds them
// exactly; no input of either check is within `threshold_margin` of its decision
// threshold, so that the checks' answers do not depend on rounding.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <hybrid/geometry/segment_distance.hpp>
#include <hybrid/geometry/two_link_ik.hpp>

#include "draw.hpp"
#include "manipulation/checks.hpp"
#include "manipulation/instance.hpp"
#include "random.hpp"

namespace hybrid_gen {

struct manipulation_params {
    int width = 11, height = 11;
    double density = 0.03; ///< probability that a cell is blocked
    int rods = 1;
    int obstacles = 3;
    range carry{2, 4}; ///< each rod's translation, in 4-neighbour steps
};

inline constexpr double threshold_margin = 1e-7;

/// Metres from whole millimetres.
inline double mm(int millimetres) { return millimetres / 1000.0; }

/// The shoulders of the benchmark: 0.3 m beyond the table's two x-sides, level
/// with its middle row, 0.35 m up ((-0.3, 0.5, 0.35) and (1.3, 0.5, 0.35) on 11×11).
inline void place_shoulders(manipulation::instance& in) {
    const int cell_mm = 100, y = (in.height - 1) * cell_mm / 2;
    in.robots[0].shoulder = {mm(-300), mm(y), mm(350)};
    in.robots[1].shoulder = {mm((in.width - 1) * cell_mm + 300), mm(y), mm(350)};
}

/// Whether some L_rob input (a pair of end-effector cells) lies within
/// threshold_margin of a decision: reach limits and link clearances.
inline bool robots_near_threshold(const manipulation::instance& in) {
    const auto& g = in.geo;
    auto near = [](double a, double b) { return std::abs(a - b) < threshold_margin; };
    std::vector<std::optional<manipulation::arm_pose>> arms[2];
    for (int r = 0; r < 2; ++r)
        for (int i = 0; i < in.cells(); ++i) {
            const double d = (in.point(in.cell_at(i)) - in.robots[r].shoulder).norm();
            if (near(d, g.upper_arm + g.forearm) || near(d, std::abs(g.upper_arm - g.forearm))) return true;
            arms[r].push_back(manipulation::reach(in, r, in.cell_at(i)));
        }
    using hybrid::geometry::segment_distance;
    for (const auto& a : arms[0])
        for (const auto& b : arms[1])
            if (a && b)
                for (auto [p, q] : {std::pair{a->shoulder, a->elbow}, std::pair{a->elbow, a->hand}})
                    for (auto [s, t] : {std::pair{b->shoulder, b->elbow}, std::pair{b->elbow, b->hand}})
                        if (near(segment_distance(p, q, s, t), 2 * g.link_radius)) return true;
    return false;
}

/// Whether some L_pay input (a pair of cells) lies within threshold_margin of `o`'s clearance.
inline bool payload_near_threshold(const manipulation::instance& in, const manipulation::obstacle& o) {
    for (int i = 0; i < in.cells(); ++i)
        for (int k = 0; k < in.cells(); ++k) {
            const double d =
                hybrid::geometry::segment_distance(in.point(in.cell_at(i)), in.point(in.cell_at(k)), o.p, o.q);
            if (std::abs(d - (in.geo.rod_radius + o.radius)) < threshold_margin) return true;
        }
    return false;
}

/// A post (vertical, from the table to 0.3 m) or a bar (horizontal, along x or y,
/// 6 to 10 cm above the table), anywhere over the table.
inline manipulation::obstacle draw_obstacle(const manipulation::instance& in, random& rng) {
    const int x = rng.between(0, (in.width - 1) * 100), y = rng.between(0, (in.height - 1) * 100);
    manipulation::obstacle o;
    if (rng.chance(0.5)) {
        o.p = {mm(x), mm(y), 0.0};
        o.q = {mm(x), mm(y), mm(300)};
        o.radius = mm(rng.between(20, 40));
    } else {
        const int z = rng.between(60, 100), length = rng.between(200, 300);
        const bool along_x = rng.chance(0.5);
        o.p = {mm(x), mm(y), mm(z)};
        o.q = {mm(along_x ? x + length : x), mm(along_x ? y : y + length), mm(z)};
        o.radius = mm(rng.between(8, 12));
    }
    return o;
}

/// One draw, with horizon 0; nullopt when no valid placement was found for the
/// end effectors, a rod, its goal or an obstacle.
inline std::optional<manipulation::instance> draw_manipulation(const manipulation_params& p, random& rng) {
    using manipulation::cell;
    manipulation::instance in;
    in.width = p.width, in.height = p.height;
    place_shoulders(in);
    for (int i = 0; i < in.cells(); ++i)
        if (rng.chance(p.density)) in.blocked.push_back(in.cell_at(i));
    const auto random_cell = [&] { return in.cell_at(rng.between(0, in.cells() - 1)); };
    const auto free = [&](cell c) { return in.inside(c) && !in.is_blocked(c); };

    bool placed = false;
    for (int attempt = 0; attempt < 200 && !placed; ++attempt) {
        in.robots[0].ee = random_cell(), in.robots[1].ee = random_cell();
        placed = in.robots[0].ee != in.robots[1].ee && free(in.robots[0].ee) && free(in.robots[1].ee) &&
                 manipulation::robots_clear(in, in.robots[0].ee, in.robots[1].ee);
    }
    if (!placed) return std::nullopt;

    const auto covered = [&](cell c, bool goals) {
        for (const auto& r : in.rods)
            for (cell k : goals ? r.goal : r.cells)
                if (k == c) return true;
        return false;
    };
    for (int k = 0; k < p.rods; ++k) {
        placed = false;
        for (int attempt = 0; attempt < 200 && !placed; ++attempt) {
            manipulation::rod r;
            const bool along_x = rng.chance(0.5);
            r.cells[0] = random_cell();
            r.cells[1] = {r.cells[0].x + along_x, r.cells[0].y + !along_x};
            const int d = rng.between(p.carry.lo, p.carry.hi), dx = rng.between(-d, d);
            const int dy = (rng.chance(0.5) ? 1 : -1) * (d - std::abs(dx));
            for (int e = 0; e < 2; ++e) r.goal[e] = {r.cells[e].x + dx, r.cells[e].y + dy};
            placed = true;
            for (int e = 0; e < 2; ++e)
                placed = placed && free(r.cells[e]) && free(r.goal[e]) && !covered(r.cells[e], false) &&
                         !covered(r.goal[e], true);
            if (placed) in.rods.push_back(r);
        }
        if (!placed) return std::nullopt;
    }

    for (int k = 0; k < p.obstacles; ++k) {
        placed = false;
        for (int attempt = 0; attempt < 200 && !placed; ++attempt) {
            const auto o = draw_obstacle(in, rng);
            placed = !payload_near_threshold(in, o);
            for (const auto& r : in.rods)
                placed = placed &&
                         manipulation::rod_clear_of(in.point(r.cells[0]), in.point(r.cells[1]), in.geo.rod_radius, o);
            if (placed) in.obstacles.push_back(o);
        }
        if (!placed) return std::nullopt;
    }
    return in;
}

} // namespace hybrid_gen
