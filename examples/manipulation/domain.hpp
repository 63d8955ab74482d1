#pragma once
// Robotic Manipulation (docs/domains/manipulation.md) in the library's domain
// language: two arms carry rods together over a table, under two checks: the
// arms do not collide (inverse kinematics) and a rod misses the obstacles.
#include <algorithm>
#include <cstdlib>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <hybrid/plan.hpp>

#include "checks.hpp"
#include "instance.hpp"

namespace manipulation {

struct robot_id : hybrid::fixed_objects<2> {};
struct rod_id {
    static int count(const instance& in) { return static_cast<int>(in.rods.size()); }
};
struct grid_cell {
    static int count(const instance& in) { return in.cells(); }
    static std::string label(const instance& in, int i) {
        cell c = in.cell_at(i);
        return std::to_string(c.x) + "," + std::to_string(c.y);
    }
};
/// N (0,+1), S (0,-1), E (+1,0), W (-1,0); the opposite of d is d ^ 1.
struct direction : hybrid::fixed_objects<4> {
    static std::string label(const instance&, int d) { return std::string(1, "NSEW"[d]); }
};
inline cell step(cell c, int d) {
    static constexpr int dx[] = {0, 0, 1, -1}, dy[] = {1, -1, 0, 0};
    return {c.x + dx[d], c.y + dy[d]};
}
inline cell offset_of(const rod& r) { return {r.cells[1].x - r.cells[0].x, r.cells[1].y - r.cells[0].y}; }
/// Rod o can lie with its first cell at c: both its cells on the table, none blocked.
inline bool rod_fits(const instance& in, int o, cell c) {
    cell off = offset_of(in.rods[o]), b{c.x + off.x, c.y + off.y};
    return in.inside(c) && in.inside(b) && !in.is_blocked(c) && !in.is_blocked(b);
}

struct ee_at : hybrid::functional_fluent<hybrid::args<robot_id>, grid_cell> {
    static constexpr std::string_view name = "ee";
};
struct holding : hybrid::boolean_fluent<hybrid::args<robot_id, rod_id>> {
    static constexpr std::string_view name = "holding";
};
struct rod_at : hybrid::functional_fluent<hybrid::args<rod_id>, grid_cell> {
    static constexpr std::string_view name = "rod_at";
};

struct move : hybrid::action<hybrid::args<robot_id, direction>> {
    static constexpr std::string_view name = "move";
    static void define(auto& a, int r, int d) {
        const auto& in = a.instance();
        for (int i = 0; i < in.cells(); ++i) {
            cell to = step(in.cell_at(i), d);
            if (!in.inside(to) || in.is_blocked(to))
                a.require(!a.template is<ee_at>(r, i));
            else
                a.set_when({a.template is<ee_at>(r, i)}, a.template is<ee_at>(r, in.index(to)));
        }
        for (int o = 0; o < rod_id::count(in); ++o) { // a held rod moves with both robots
            auto held = a.template is<holding>(r, o);
            a.require_when({held}, a.template is<holding>(1 - r, o));
            a.require_when({held}, a.template does<move>(1 - r, d));
            for (int i = 0; i < in.cells(); ++i) {
                if (!rod_fits(in, o, in.cell_at(i))) continue;
                cell to = step(in.cell_at(i), d);
                if (!rod_fits(in, o, to))
                    a.require_any({!held, !a.template is<rod_at>(o, i)});
                else
                    a.set_when({held, a.template is<rod_at>(o, i)}, a.template is<rod_at>(o, in.index(to)));
            }
        }
    }
};

struct grasp : hybrid::action<hybrid::args<robot_id, rod_id>> {
    static constexpr std::string_view name = "grasp";
    static void define(auto& a, int r, int o) {
        const auto& in = a.instance();
        for (int k = 0; k < rod_id::count(in); ++k) a.require(!a.template is<holding>(r, k));
        cell off = offset_of(in.rods[o]);
        for (int i = 0; i < in.cells(); ++i) { // the end effector is on one of the rod's cells
            cell c = in.cell_at(i), back{c.x - off.x, c.y - off.y};
            std::vector<hybrid::model::literal> on{!a.template is<ee_at>(r, i)};
            if (rod_fits(in, o, c)) on.push_back(a.template is<rod_at>(o, i));
            if (rod_fits(in, o, back)) on.push_back(a.template is<rod_at>(o, in.index(back)));
            a.require_any(std::move(on));
        }
        a.set(a.template is<holding>(r, o));
    }
};

struct release : hybrid::action<hybrid::args<robot_id>> {
    static constexpr std::string_view name = "release";
    static void define(auto& a, int r) {
        std::vector<hybrid::model::literal> holds_one;
        for (int o = 0; o < rod_id::count(a.instance()); ++o) {
            holds_one.push_back(a.template is<holding>(r, o));
            a.set(!a.template is<holding>(r, o));
        }
        a.require_any(std::move(holds_one));
    }
};

/// L_rob: both arms reach their cells and their links keep clear of each other.
struct robots_check {
    static constexpr std::string_view name = "rob";
    static void reads(auto& r) {
        r.template read<ee_at>(0);
        r.template read<ee_at>(1);
    }
    static bool feasible(const instance& in, int, std::span<const int> v) {
        return robots_clear(in, in.cell_at(v[0]), in.cell_at(v[1]));
    }
    static std::vector<std::uint8_t> precompute(const instance& in, int) { return robots_table(in); }
};

/// L_pay: a rod keeps clear of every obstacle (one check per rod).
struct payload_check {
    static constexpr std::string_view name = "pay";
    using per = rod_id;
    static void reads(auto& r, int o) { r.template read<rod_at>(o); }
    static bool feasible(const instance& in, int o, std::span<const int> v) {
        return rod_clear_at(in, in.cell_at(v[0]), offset_of(in.rods[o]));
    }
    /// Only this rod's pairs (A, A + offset): W·H inputs, not L_pay's whole pair table.
    static std::vector<std::uint8_t> precompute(const instance& in, int o) {
        return payload_table(in, offset_of(in.rods[o]));
    }
};

/// A lower bound on the steps to the goal, for the state-space search: what the
/// generic bound (each rod's own distance, the largest) cannot see. A rod moves
/// only while both robots hold it, and a robot holds one rod at a time, so
///   - each step moves at most one rod by one cell: the rods' Manhattan distances add up;
///   - before the first rod o* of those off their goal moves, each robot r not yet holding it
///     moves its end effector onto one of o*'s cells, grasps (one step) and first
///     releases what it holds (one step);
///   - each further rod off its goal needs, after o* moved, one robot to release and
///     grasp again: two steps in which no rod moves.
/// Steps: sum of distances + 2 (rods off goal - 1) + min over o* of max over r of r's
/// preparation. Blocked cells and the other arm are ignored, so it never overestimates.
struct rods_to_goal {
    // values: ee(0), ee(1), rod_at(o) for each rod, then holding(r, o) robot by robot
    static void reads(auto& r) {
        const int rods = rod_id::count(r.instance());
        r.template read<ee_at>(0);
        r.template read<ee_at>(1);
        for (int o = 0; o < rods; ++o) r.template read<rod_at>(o);
        for (int rb = 0; rb < 2; ++rb)
            for (int o = 0; o < rods; ++o) r.template read<holding>(rb, o);
    }
    static int steps(const instance& in, std::span<const int> v) {
        const int rods = rod_id::count(in);
        auto held = [&](int r, int o) { return v[2 + rods + r * rods + o] != 0; };
        auto manhattan = [](cell a, cell b) { return std::abs(a.x - b.x) + std::abs(a.y - b.y); };
        int sum = 0, off_goal = 0, first = std::numeric_limits<int>::max();
        for (int o = 0; o < rods; ++o) {
            const cell at = in.cell_at(v[2 + o]), goal = in.rods[o].goal[0];
            if (at == goal) continue;
            sum += manhattan(at, goal);
            ++off_goal;
            const cell off = offset_of(in.rods[o]), other{at.x + off.x, at.y + off.y};
            int prepare = 0;
            for (int r = 0; r < 2; ++r) {
                if (held(r, o)) continue;
                const cell ee = in.cell_at(v[r]);
                bool holds_other = false;
                for (int k = 0; k < rods; ++k) holds_other = holds_other || held(r, k);
                prepare =
                    std::max(prepare, std::min(manhattan(ee, at), manhattan(ee, other)) + 1 + (holds_other ? 1 : 0));
            }
            first = std::min(first, prepare);
        }
        return off_goal == 0 ? 0 : sum + 2 * (off_goal - 1) + first;
    }
};

struct domain {
    using instance = manipulation::instance;
    using fluents = hybrid::list<ee_at, holding, rod_at>;
    using actions = hybrid::list<move, grasp, release>;
    using checks = hybrid::list<robots_check, payload_check>;
    using goal_bound = rods_to_goal;

    static void initial(auto& s) {
        const auto& in = s.instance();
        for (int r = 0; r < 2; ++r) s.set(s.template is<ee_at>(r, in.index(in.robots[r].ee)));
        for (int o = 0; o < rod_id::count(in); ++o) s.set(s.template is<rod_at>(o, in.index(in.rods[o].cells[0])));
    }
    static void goal(auto& g) {
        const auto& in = g.instance();
        for (int o = 0; o < rod_id::count(in); ++o) g.require(g.template is<rod_at>(o, in.index(in.rods[o].goal[0])));
    }
    static void invariants(auto& s) {
        const auto& in = s.instance();
        for (int i = 0; i < in.cells(); ++i) {
            s.never({s.template is<ee_at>(0, i), s.template is<ee_at>(1, i)});
            if (in.is_blocked(in.cell_at(i)))
                for (int r = 0; r < 2; ++r) s.never({s.template is<ee_at>(r, i)});
        }
        const int rods = rod_id::count(in);
        for (int r = 0; r < 2; ++r) {
            std::vector<hybrid::model::literal> held;
            for (int o = 0; o < rods; ++o) held.push_back(s.template is<holding>(r, o));
            s.at_most_one(std::move(held));
        }
        for (int o = 0; o < rods; ++o)
            for (int i = 0; i < in.cells(); ++i)
                if (!rod_fits(in, o, in.cell_at(i))) s.never({s.template is<rod_at>(o, i)});
        for (int o = 0; o < rods; ++o) // rods do not overlap
            for (int p = o + 1; p < rods; ++p)
                for (int i = 0; i < in.cells(); ++i)
                    for (int j = 0; j < in.cells(); ++j)
                        if (rod_fits(in, o, in.cell_at(i)) && rod_fits(in, p, in.cell_at(j)) && overlap(in, o, i, p, j))
                            s.never({s.template is<rod_at>(o, i), s.template is<rod_at>(p, j)});
    }
    /// A held rod lies under the end effector that holds it: a grasp needs the end
    /// effector on one of the rod's cells, and while it holds, each move takes the
    /// rod along with it (both robots hold and move the same way). Implied, so the
    /// plans are the same; stated, the SAT search need not learn it again in every
    /// state (rm-05 INT ALL: about a fifth of the conflicts, docs/results.md).
    static void implied(auto& s) {
        const auto& in = s.instance();
        for (int r = 0; r < 2; ++r)
            for (int o = 0; o < rod_id::count(in); ++o) {
                const cell off = offset_of(in.rods[o]);
                for (int i = 0; i < in.cells(); ++i) {
                    if (!rod_fits(in, o, in.cell_at(i))) continue;
                    const cell c = in.cell_at(i), b{c.x + off.x, c.y + off.y};
                    s.clause({!s.template is<holding>(r, o), !s.template is<rod_at>(o, i), s.template is<ee_at>(r, i),
                              s.template is<ee_at>(r, in.index(b))});
                }
            }
    }
    static void step_rules(auto& s) {
        for (int r = 0; r < 2; ++r) { // at most one action per robot
            auto mine = s.template all<move>([r](int rr, int) { return rr == r; });
            for (auto a : s.template all<grasp>([r](int rr, int) { return rr == r; })) mine.push_back(a);
            for (auto a : s.template all<release>([r](int rr) { return rr == r; })) mine.push_back(a);
            s.at_most_one(mine);
        }
        s.at_least_one(s.all_actions());
        const auto& in = s.instance();
        for (int d = 0; d < 4; ++d) // the robots never swap cells
            for (int i = 0; i < in.cells(); ++i) {
                cell other = step(in.cell_at(i), d);
                if (in.inside(other))
                    s.never({s.template does<move>(0, d), s.template does<move>(1, d ^ 1), s.template is<ee_at>(0, i),
                             s.template is<ee_at>(1, in.index(other))});
            }
    }

private:
    static bool overlap(const instance& in, int o, int i, int p, int j) {
        cell a = in.cell_at(i), b = in.cell_at(j), oa = offset_of(in.rods[o]), ob = offset_of(in.rods[p]);
        cell ca[] = {a, {a.x + oa.x, a.y + oa.y}}, cb[] = {b, {b.x + ob.x, b.y + ob.y}};
        for (auto x : ca)
            for (auto y : cb)
                if (x == y) return true;
        return false;
    }
};

} // namespace manipulation
