#pragma once
// Strict loader for manipulation instance files (docs/domains/manipulation.md,
// "Instance file"). Every problem is a hybrid::input_error "<file>: <field>: <what>".
#include <cstdlib>
#include <string>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "../common/strict_json.hpp"
#include "checks.hpp"
#include "instance.hpp"

namespace manipulation {

/// Largest width or height accepted (keeps index arithmetic and tables in range).
inline constexpr int max_grid_side = 1000;

/// The instance described by `j`; `source` names the file in messages. `name` defaults
/// to the file's stem, `geometry` and each of its fields to the defaults of `geometry`.
inline instance parse_instance(const nlohmann::json& j, const std::string& source) {
    using namespace strict_json;
    const object top(
        j, source, "",
        {"domain", "name", "width", "height", "blocked", "robots", "rods", "obstacles", "horizon", "geometry"});
    instance in;

    if (const auto domain = to_string(top.required("domain"), source, "domain"); domain != "manipulation")
        fail(source, "domain", "expected \"manipulation\", got \"" + domain + "\"");
    const json* name = top.optional("name");
    in.name = name ? to_string(*name, source, "name") : stem(source);

    for (auto [key, side] : {std::pair{"width", &in.width}, std::pair{"height", &in.height}}) {
        *side = to_int(top.required(key), source, key);
        if (*side < 1 || *side > max_grid_side)
            fail(source, key, std::to_string(*side) + " is not in [1, " + std::to_string(max_grid_side) + "]");
    }
    const std::string grid = std::to_string(in.width) + "x" + std::to_string(in.height) + " grid";
    const auto grid_cell = [&](const json& value, const std::string& field) {
        const cell c = to_cell<cell>(value, source, field);
        if (!in.inside(c)) fail(source, field, "cell " + cell_text(c) + " is outside the " + grid);
        return c;
    };
    const auto free_cell = [&](const json& value, const std::string& field) {
        const cell c = grid_cell(value, field);
        if (in.is_blocked(c)) fail(source, field, "cell " + cell_text(c) + " is blocked");
        return c;
    };
    const auto point = [&](const json& value, const std::string& field) {
        to_array(value, source, field, 3);
        Eigen::Vector3d v;
        for (int i = 0; i < 3; ++i) v[i] = to_number(value[i], source, element_name(field, i));
        return v;
    };

    // Geometry first: the checks of the initial state below need it.
    if (const json* geo = top.optional("geometry")) {
        const object g(*geo, source, "geometry",
                       {"cell", "work_height", "upper_arm", "forearm", "link_radius", "rod_radius"});
        struct length {
            const char* key;
            double* value;
            bool positive; // else only non-negative
        };
        for (const length& l :
             {length{"cell", &in.geo.cell, true}, length{"work_height", &in.geo.work_height, false},
              length{"upper_arm", &in.geo.upper_arm, true}, length{"forearm", &in.geo.forearm, true},
              length{"link_radius", &in.geo.link_radius, false}, length{"rod_radius", &in.geo.rod_radius, false}})
            if (const json* v = g.optional(l.key)) {
                *l.value = to_number(*v, source, g.field(l.key));
                if (l.positive ? !(*l.value > 0) : *l.value < 0)
                    fail(source, g.field(l.key), l.positive ? "must be positive" : "must not be negative");
            }
    }

    const json& blocked = to_array(top.required("blocked"), source, "blocked");
    for (std::size_t i = 0; i < blocked.size(); ++i)
        in.blocked.push_back(grid_cell(blocked[i], element_name("blocked", i)));

    const json& robots = to_array(top.required("robots"), source, "robots", in.robots.size());
    for (std::size_t i = 0; i < in.robots.size(); ++i) {
        const object r(robots[i], source, element_name("robots", i), {"shoulder", "ee"});
        in.robots[i].shoulder = point(r.required("shoulder"), r.field("shoulder"));
        in.robots[i].ee = free_cell(r.required("ee"), r.field("ee"));
    }
    if (in.robots[0].ee == in.robots[1].ee)
        fail(source, "robots[1].ee", "cell " + cell_text(in.robots[1].ee) + " already holds robots[0]'s end effector");

    const json& rods = to_array(top.required("rods"), source, "rods");
    for (std::size_t i = 0; i < rods.size(); ++i) {
        const std::string name_i = element_name("rods", i);
        const object r(rods[i], source, name_i, {"cells", "goal"});
        rod o;
        const json& cells = to_array(r.required("cells"), source, r.field("cells"), 2);
        const json& goal = to_array(r.required("goal"), source, r.field("goal"), 2);
        for (std::size_t k = 0; k < 2; ++k) {
            o.cells[k] = free_cell(cells[k], element_name(r.field("cells"), k));
            o.goal[k] = free_cell(goal[k], element_name(r.field("goal"), k));
        }
        if (std::abs(o.cells[0].x - o.cells[1].x) + std::abs(o.cells[0].y - o.cells[1].y) != 1)
            fail(source, r.field("cells"),
                 "cells " + cell_text(o.cells[0]) + " and " + cell_text(o.cells[1]) + " are not 4-neighbours");
        if (o.goal[0].x - o.cells[0].x != o.goal[1].x - o.cells[1].x ||
            o.goal[0].y - o.cells[0].y != o.goal[1].y - o.cells[1].y)
            fail(source, r.field("goal"),
                 "not a translation of cells: " + cell_text(o.goal[0]) + ", " + cell_text(o.goal[1]) + " is not " +
                     cell_text(o.cells[0]) + ", " + cell_text(o.cells[1]) + " shifted by one offset");
        for (std::size_t other = 0; other < in.rods.size(); ++other)
            for (const cell& a : o.cells)
                for (const cell& b : in.rods[other].cells)
                    if (a == b)
                        fail(source, r.field("cells"),
                             "cell " + cell_text(a) + " is also covered by " + element_name("rods", other));
        in.rods.push_back(o);
    }

    const json& obstacles = to_array(top.required("obstacles"), source, "obstacles");
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
        const object o(obstacles[i], source, element_name("obstacles", i), {"p", "q", "radius"});
        obstacle ob;
        ob.p = point(o.required("p"), o.field("p"));
        ob.q = point(o.required("q"), o.field("q"));
        ob.radius = to_number(o.required("radius"), source, o.field("radius"));
        if (ob.radius < 0) fail(source, o.field("radius"), "must not be negative");
        in.obstacles.push_back(ob);
    }

    in.horizon = to_int(top.required("horizon"), source, "horizon");
    if (in.horizon < 0) fail(source, "horizon", std::to_string(in.horizon) + " is negative");

    // The initial state: end effectors at their cells, rods at their cells.
    for (int r = 0; r < 2; ++r)
        if (!reach(in, r, in.robots[r].ee))
            fail(source, element_name("robots", r) + ".ee",
                 "initial state fails L_rob: cell " + cell_text(in.robots[r].ee) + " is out of the arm's reach");
    if (!robots_clear(in, in.robots[0].ee, in.robots[1].ee))
        fail(source, "robots",
             "initial state fails L_rob: the arms collide with end effectors at " + cell_text(in.robots[0].ee) +
                 " and " + cell_text(in.robots[1].ee));
    for (std::size_t i = 0; i < in.rods.size(); ++i) {
        const Eigen::Vector3d a = in.point(in.rods[i].cells[0]), b = in.point(in.rods[i].cells[1]);
        for (std::size_t k = 0; k < in.obstacles.size(); ++k)
            if (!rod_clear_of(a, b, in.geo.rod_radius, in.obstacles[k]))
                fail(source, element_name("rods", i) + ".cells",
                     "initial state fails L_pay: the rod collides with " + element_name("obstacles", k));
    }
    return in;
}

/// The instance in the file at `path` (named as given in messages).
inline instance load_instance(const std::string& path) { return parse_instance(strict_json::read_file(path), path); }

} // namespace manipulation
