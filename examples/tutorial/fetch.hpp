#pragma once
// A tutorial domain: a mobile manipulator fetches a cup on a small grid. Its
// base and its hand move one cell at a time; the cup moves with the hand while
// held. Low-level check `reach`: the hand must stay within the arm's reach of
// the shoulder on the base (a 3-D distance, computed with Eigen).
#include <Eigen/Core>
#include <span>
#include <string>
#include <string_view>

#include <hybrid/plan.hpp>

namespace fetch {

struct instance {
    int width = 4, height = 3;
    int base = 0, hand = 0, cup = 0, goal = 0; // cells, index = x * height + y
    int horizon = 4;
    double shoulder_height = 0.5, arm_min = 0.3, arm_max = 1.2;
    int cell(int x, int y) const { return x * height + y; }
};

struct cell {
    static int count(const instance& in) { return in.width * in.height; }
    static std::string label(const instance& in, int c) {
        return std::to_string(c / in.height) + "," + std::to_string(c % in.height);
    }
};
struct direction : hybrid::fixed_objects<4> {
    static std::string label(const instance&, int d) { return std::string(1, "NSEW"[d]); }
};

/// The cell one step from c in direction d, or -1 off the grid.
inline int step(const instance& in, int c, int d) {
    static constexpr int dx[] = {0, 0, 1, -1}, dy[] = {1, -1, 0, 0};
    int x = c / in.height + dx[d], y = c % in.height + dy[d];
    return x < 0 || y < 0 || x >= in.width || y >= in.height ? -1 : in.cell(x, y);
}

struct base_at : hybrid::functional_fluent<hybrid::args<>, cell> {
    static constexpr std::string_view name = "base_at";
};
struct hand_at : hybrid::functional_fluent<hybrid::args<>, cell> {
    static constexpr std::string_view name = "hand_at";
};
struct cup_at : hybrid::functional_fluent<hybrid::args<>, cell> {
    static constexpr std::string_view name = "cup_at";
};
struct holding : hybrid::boolean_fluent<hybrid::args<>> {
    static constexpr std::string_view name = "holding";
};

/// Moves a functional fluent one cell in direction d, from wherever it is.
template <class Fluent> void move_along(auto& a, int d, std::initializer_list<hybrid::model::literal> also = {}) {
    const auto& in = a.instance();
    for (int c = 0; c < cell::count(in); ++c) {
        int to = step(in, c, d);
        if (to < 0 && also.size() == 0)
            a.require(!a.template is<Fluent>(c)); // never off the grid
        else if (to < 0)
            a.require_when({*also.begin()}, !a.template is<Fluent>(c)); // only when it moves
        else if (also.size() == 0)
            a.set_when({a.template is<Fluent>(c)}, a.template is<Fluent>(to));
        else
            a.set_when({a.template is<Fluent>(c), *also.begin()}, a.template is<Fluent>(to));
    }
}

struct drive : hybrid::action<hybrid::args<direction>> {
    static constexpr std::string_view name = "drive";
    static void define(auto& a, int d) { move_along<base_at>(a, d); }
};
struct reach : hybrid::action<hybrid::args<direction>> {
    static constexpr std::string_view name = "reach";
    static void define(auto& a, int d) {
        move_along<hand_at>(a, d);
        move_along<cup_at>(a, d, {a.template is<holding>()}); // the held cup follows the hand
    }
};
struct grasp : hybrid::action<hybrid::args<>> {
    static constexpr std::string_view name = "grasp";
    static void define(auto& a) {
        a.require(!a.template is<holding>());
        for (int c = 0; c < cell::count(a.instance()); ++c) // the hand is where the cup is
            a.require_when({a.template is<hand_at>(c)}, a.template is<cup_at>(c));
        a.set(a.template is<holding>());
    }
};
struct release : hybrid::action<hybrid::args<>> {
    static constexpr std::string_view name = "release";
    static void define(auto& a) {
        a.require(a.template is<holding>());
        a.set(!a.template is<holding>());
    }
};

/// The arm reaches the hand's cell from the shoulder above the base.
struct arm_reach {
    static constexpr std::string_view name = "reach";
    static void reads(auto& r) {
        r.template read<base_at>();
        r.template read<hand_at>();
    }
    static bool feasible(const instance& in, int, std::span<const int> v) {
        Eigen::Vector3d shoulder(v[0] / in.height, v[0] % in.height, in.shoulder_height);
        Eigen::Vector3d hand(v[1] / in.height, v[1] % in.height, 0.0);
        double d = (hand - shoulder).norm();
        return d >= in.arm_min && d <= in.arm_max;
    }
};

struct domain {
    using instance = fetch::instance;
    using fluents = hybrid::list<base_at, hand_at, cup_at, holding>;
    using actions = hybrid::list<drive, reach, grasp, release>;
    using checks = hybrid::list<arm_reach>;

    static void initial(auto& s) {
        const auto& in = s.instance();
        s.set(s.template is<base_at>(in.base));
        s.set(s.template is<hand_at>(in.hand));
        s.set(s.template is<cup_at>(in.cup));
    }
    static void goal(auto& g) {
        g.require(g.template is<cup_at>(g.instance().goal));
        g.require(!g.template is<holding>());
    }
    static void step_rules(auto& s) { // one action per step
        s.at_most_one(s.all_actions());
        s.at_least_one(s.all_actions());
    }
};

} // namespace fetch
