#pragma once
// A small hand-written domain for the tests of model/, encode/ and strategy/:
// a robot on a line of cells toggles lamps. It uses what the benchmark domains
// use (a functional and a boolean fluent, static applicability, conditional
// effects, step rules, an exclusion, a whole-state check and a per-object
// check with a guard) on an input space small enough for brute force.
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include <hybrid/plan.hpp>

namespace toy {

struct instance {
    int cells = 3;
    int start = 0;
    int horizon = 4;
    int max_on = 2;                   ///< check "power": at most this many lamps on
    int forbidden = -1;               ///< check "glare": the robot never stands on this cell while lamp 0 is on
    int throw_at = -1;                ///< check "power" throws when this many lamps are on
    bool no_initial_position = false; ///< misuse: S0 without a robot position
    bool two_positions = false;       ///< misuse: S0 with two robot positions
    int toggle_arg_offset = 0;        ///< misuse: toggle refers to lamp c + offset
};

struct cell {
    static int count(const instance& in) { return in.cells; }
};
struct direction : hybrid::fixed_objects<2> {
    static std::string label(const instance&, int d) { return d == 0 ? "R" : "L"; }
};

struct on : hybrid::boolean_fluent<hybrid::args<cell>> {
    static constexpr std::string_view name = "on";
};
struct at : hybrid::functional_fluent<hybrid::args<>, cell> {
    static constexpr std::string_view name = "at";
};

/// Flips the lamp under the robot: two conditional effects.
struct toggle : hybrid::action<hybrid::args<cell>> {
    static constexpr std::string_view name = "toggle";
    static void define(auto& a, int c) {
        int lamp = c + a.instance().toggle_arg_offset;
        a.require(a.template is<at>(c));
        a.set_when({a.template is<on>(lamp)}, !a.template is<on>(lamp));
        a.set_when({!a.template is<on>(lamp)}, a.template is<on>(lamp));
    }
};
/// One cell right (R) or left (L), never off the line.
struct move : hybrid::action<hybrid::args<direction>> {
    static constexpr std::string_view name = "move";
    static void define(auto& a, int d) {
        const int n = a.instance().cells;
        for (int c = 0; c < n; ++c) {
            int to = d == 0 ? c + 1 : c - 1;
            if (to < 0 || to >= n)
                a.require(!a.template is<at>(c));
            else
                a.set_when({a.template is<at>(c)}, a.template is<at>(to));
        }
    }
};
/// Teleports to any cell but the last one (static applicability).
struct jump : hybrid::action<hybrid::args<cell>> {
    static constexpr std::string_view name = "jump";
    static bool applicable(const instance& in, int c) { return c != in.cells - 1; }
    static void define(auto& a, int c) { a.set(a.template is<at>(c)); }
};

struct power {
    static constexpr std::string_view name = "power";
    static void reads(auto& r) {
        for (int c = 0; c < r.template count<cell>(); ++c) r.template read<on>(c);
    }
    static bool feasible(const instance& in, int, std::span<const int> v) {
        int lit = 0;
        for (int x : v) lit += x;
        if (lit == in.throw_at) throw std::runtime_error("power meter broken");
        return lit <= in.max_on;
    }
};
/// Per lamp, applies only while that lamp is on.
struct glare {
    static constexpr std::string_view name = "glare";
    using per = cell;
    static void reads(auto& r, int l) {
        r.template guard<on>(true, l);
        r.template read<at>();
    }
    static bool feasible(const instance& in, int l, std::span<const int> v) {
        return !(l == 0 && v[0] == in.forbidden);
    }
};

struct domain {
    using instance = toy::instance;
    using fluents = hybrid::list<on, at>;
    using actions = hybrid::list<toggle, move, jump>;
    using checks = hybrid::list<power, glare>;

    static void initial(auto& s) {
        const auto& in = s.instance();
        if (!in.no_initial_position) s.set(s.template is<at>(in.start));
        if (in.two_positions) s.set(s.template is<at>((in.start + 1) % in.cells));
    }
    static void goal(auto& g) {
        for (int c = 0; c < g.template count<cell>(); ++c) g.require(g.template is<on>(c));
    }
    static void step_rules(auto& s) {
        s.at_most_one(s.template all<move>());
        s.at_most_one(s.template all<jump>());
        s.exclusive(s.template all<move>(), s.template all<jump>());
        s.at_least_one(s.all_actions());
    }
};

} // namespace toy
