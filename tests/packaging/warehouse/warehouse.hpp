#pragma once
// A small warehouse domain, written as a user of the library writes one: a
// robot on a grid carries parcels to the dock. Two low-level checks: the
// robot keeps its clearance from the shelves (Eigen), and what it carries
// stays within its payload.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include <hybrid/plan.hpp>

namespace warehouse {

struct instance {
    std::string name;
    int width = 3, height = 3;
    int robot = 0;               // cells, index = x * height + y
    std::vector<int> parcels;    // each parcel's cell
    std::vector<double> weights; // each parcel's weight
    int dock = 0;
    std::vector<int> shelves; // cells the robot must keep clear of
    double clearance = 0.9, capacity = 1;
    int horizon = 6;
    int cell(int x, int y) const { return x * height + y; }
};

struct cell {
    static int count(const instance& in) { return in.width * in.height; }
    static std::string label(const instance& in, int c) {
        return std::to_string(c / in.height) + "," + std::to_string(c % in.height);
    }
};
struct parcel {
    static int count(const instance& in) { return static_cast<int>(in.parcels.size()); }
    static std::string label(const instance&, int p) { return std::to_string(p); }
};
struct direction : hybrid::fixed_objects<4> {
    static std::string label(const instance&, int d) { return std::string(1, "NSEW"[d]); }
};

inline int step(const instance& in, int c, int d) {
    static constexpr int dx[] = {0, 0, 1, -1}, dy[] = {1, -1, 0, 0};
    const int x = c / in.height + dx[d], y = c % in.height + dy[d];
    return x < 0 || y < 0 || x >= in.width || y >= in.height ? -1 : in.cell(x, y);
}

struct robot_at : hybrid::functional_fluent<hybrid::args<>, cell> {
    static constexpr std::string_view name = "robot_at";
};
struct parcel_at : hybrid::functional_fluent<hybrid::args<parcel>, cell> {
    static constexpr std::string_view name = "parcel_at";
};
struct carried : hybrid::boolean_fluent<hybrid::args<parcel>> {
    static constexpr std::string_view name = "carried";
};

struct move : hybrid::action<hybrid::args<direction>> {
    static constexpr std::string_view name = "move";
    static void define(auto& a, int d) {
        const auto& in = a.instance();
        for (int c = 0; c < cell::count(in); ++c) {
            const int to = step(in, c, d);
            if (to < 0) {
                a.require(!a.template is<robot_at>(c)); // never off the grid
                continue;
            }
            a.set_when({a.template is<robot_at>(c)}, a.template is<robot_at>(to));
            for (int p = 0; p < parcel::count(in); ++p) // what it carries goes with it
                a.set_when({a.template is<parcel_at>(p, c), a.template is<carried>(p)},
                           a.template is<parcel_at>(p, to));
        }
    }
};
struct pick : hybrid::action<hybrid::args<parcel>> {
    static constexpr std::string_view name = "pick";
    static void define(auto& a, int p) {
        a.require(!a.template is<carried>(p));
        for (int c = 0; c < cell::count(a.instance()); ++c)
            a.require_when({a.template is<robot_at>(c)}, a.template is<parcel_at>(p, c));
        a.set(a.template is<carried>(p));
    }
};
struct drop : hybrid::action<hybrid::args<parcel>> {
    static constexpr std::string_view name = "drop";
    static void define(auto& a, int p) {
        a.require(a.template is<carried>(p));
        a.set(!a.template is<carried>(p));
    }
};

/// The robot keeps its clearance from every shelf.
struct clearance {
    static constexpr std::string_view name = "clear";
    static void reads(auto& r) { r.template read<robot_at>(); }
    static bool feasible(const instance& in, int, std::span<const int> v) {
        const Eigen::Vector2d robot(v[0] / in.height, v[0] % in.height);
        for (int s : in.shelves)
            if ((robot - Eigen::Vector2d(s / in.height, s % in.height)).norm() < in.clearance) return false;
        return true;
    }
};

/// The parcels carried at once weigh at most the robot's capacity.
struct payload {
    static constexpr std::string_view name = "load";
    static void reads(auto& r) {
        for (int p = 0; p < r.template count<parcel>(); ++p) r.template read<carried>(p);
    }
    static bool feasible(const instance& in, int, std::span<const int> v) {
        double total = 0;
        for (std::size_t p = 0; p < v.size(); ++p) total += v[p] ? in.weights[p] : 0.0;
        return total <= in.capacity;
    }
};

struct domain {
    using instance = warehouse::instance;
    using fluents = hybrid::list<robot_at, parcel_at, carried>;
    using actions = hybrid::list<move, pick, drop>;
    using checks = hybrid::list<clearance, payload>;

    static void initial(auto& s) {
        const auto& in = s.instance();
        s.set(s.template is<robot_at>(in.robot));
        for (int p = 0; p < parcel::count(in); ++p) s.set(s.template is<parcel_at>(p, in.parcels[p]));
    }
    static void goal(auto& g) {
        for (int p = 0; p < parcel::count(g.instance()); ++p) {
            g.require(g.template is<parcel_at>(p, g.instance().dock));
            g.require(!g.template is<carried>(p));
        }
    }
    static void step_rules(auto& s) { // one action per step
        s.at_most_one(s.all_actions());
        s.at_least_one(s.all_actions());
    }
};

} // namespace warehouse
