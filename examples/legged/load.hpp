#pragma once
// Strict loader for legged instance files (docs/domains/legged.md, "Instance file").
// Every problem is a hybrid::input_error "<file>: <field>: <what>".
#include <string>

#include <nlohmann/json.hpp>

#include "../common/strict_json.hpp"
#include "checks.hpp"
#include "instance.hpp"

namespace legged {

/// Largest width or height accepted (keeps index arithmetic and tables in range).
inline constexpr int max_grid_side = 1000;

/// The instance described by `j`; `source` names the file in messages. `name` defaults
/// to the file's stem, `geometry` and each of its fields to the defaults of `geometry`.
inline instance parse_instance(const nlohmann::json& j, const std::string& source) {
    using namespace strict_json;
    const object top(j, source, "",
                     {"domain", "name", "width", "height", "blocked", "legs", "cm", "goal", "horizon", "geometry"});
    instance in;

    if (const auto domain = to_string(top.required("domain"), source, "domain"); domain != "legged")
        fail(source, "domain", "expected \"legged\", got \"" + domain + "\"");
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

    const json& blocked = to_array(top.required("blocked"), source, "blocked");
    for (std::size_t i = 0; i < blocked.size(); ++i)
        in.blocked.push_back(grid_cell(blocked[i], element_name("blocked", i)));

    const json& legs = to_array(top.required("legs"), source, "legs", in.legs.size());
    for (std::size_t i = 0; i < in.legs.size(); ++i) {
        const std::string field = element_name("legs", i);
        in.legs[i] = grid_cell(legs[i], field);
        if (in.is_blocked(in.legs[i])) fail(source, field, "cell " + cell_text(in.legs[i]) + " is blocked");
        for (std::size_t k = 0; k < i; ++k)
            if (in.legs[k] == in.legs[i])
                fail(source, field, "cell " + cell_text(in.legs[i]) + " already holds legs[" + std::to_string(k) + "]");
    }
    in.cm = grid_cell(top.required("cm"), "cm");
    in.goal = grid_cell(top.required("goal"), "goal");

    in.horizon = to_int(top.required("horizon"), source, "horizon");
    if (in.horizon < 0) fail(source, "horizon", std::to_string(in.horizon) + " is negative");

    if (const json* geo = top.optional("geometry")) {
        const object g(*geo, source, "geometry", {"body_height", "leg_length"});
        if (const json* v = g.optional("body_height")) {
            in.geo.body_height = to_number(*v, source, g.field("body_height"));
            if (in.geo.body_height < 0) fail(source, g.field("body_height"), "must not be negative");
        }
        if (const json* v = g.optional("leg_length")) {
            in.geo.leg_length = to_number(*v, source, g.field("leg_length"));
            if (!(in.geo.leg_length > 0)) fail(source, g.field("leg_length"), "must be positive");
        }
    }

    // The initial state: all legs grounded, so both checks apply to all four.
    for (std::size_t i = 0; i < in.legs.size(); ++i)
        if (!leg_in_reach(in.geo, in.legs[i], in.cm))
            fail(source, element_name("legs", i),
                 "initial state fails L_leg: cell " + cell_text(in.legs[i]) + " is out of reach of the CM at " +
                     cell_text(in.cm));
    if (!balanced(in.legs, in.cm))
        fail(source, "cm",
             "initial state fails L_bal: " + cell_text(in.cm) +
                 " is not strictly inside the support polygon of the legs");
    return in;
}

/// The instance in the file at `path` (named as given in messages).
inline instance load_instance(const std::string& path) { return parse_instance(strict_json::read_file(path), path); }

} // namespace legged
