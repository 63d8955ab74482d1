#pragma once
// Differential planning on random tiny instances: each instance is built as JSON and
// goes through the domain's strict loader (only valid ones are kept), then every
// strategy spec (8 names per check) plans it in ALL mode. A spec's plans must equal, as
// a set of canonical plans, the plans that breadth-first enumeration finds when it
// keeps the states that pass the checks the spec checks (model/explore.hpp); so every
// spec checking the same checks gives the same plans, whatever the strategies.
#include <catch2/catch.hpp>

#include <functional>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <hybrid/dispatch.hpp>
#include <hybrid/model/explore.hpp>

#include "support/planning.hpp"

namespace reliability {

/// Keeps the states on which every ground check of a kind in `checked` passes.
template <class D>
std::function<bool(const hybrid::model::state&)>
passes(const typename D::instance& in, const hybrid::model::ground_problem& g, std::vector<bool> checked) {
    return [&in, &g, checked](const hybrid::model::state& s) {
        std::vector<int> values;
        for (const auto& c : g.checks) {
            if (!checked[c.kind] || !hybrid::model::applies(c, s)) continue;
            hybrid::model::read_inputs(c, s, values);
            if (!hybrid::model::evaluate_check<D>(in, c.kind, c.object, values)) return false;
        }
        return true;
    };
}

/// Loads random instances from `generate(rng)` until `wanted` are valid (input_error
/// rejects the others), then checks every spec on each against the enumeration.
template <class D, class Generate, class Parse>
void every_spec_agrees_with_enumeration(std::uint64_t seed, int wanted, Generate generate, Parse parse) {
    std::mt19937_64 rng(seed);
    const auto names = hybrid::check_names<D>();
    int valid = 0, attempts = 0, with_plans = 0, compared = 0;
    while (valid < wanted && attempts < 200 * wanted) {
        ++attempts;
        const nlohmann::json j = generate(rng);
        typename D::instance in;
        try {
            in = parse(j, "random.json");
        } catch (const hybrid::input_error&) {
            continue;
        }
        ++valid;
        const auto g = hybrid::model::lower<D>(in);
        INFO("instance " << j.dump());
        std::map<std::vector<bool>, std::uint64_t> expected_by_checked;
        for (const auto& spec : test_support::all_specs<D>()) {
            std::vector<hybrid::strategy_choice> choices;
            try {
                choices = hybrid::parse_strategy_spec(spec, names);
            } catch (const hybrid::input_error& e) { // two Replan modes: refused by design
                REQUIRE_THAT(e.what(), Catch::Contains("must use the same mode"));
                continue;
            }
            const std::vector<bool> checked = test_support::checked_checks(choices);
            // The enumeration depends only on which checks are checked: once per set of them.
            auto known = expected_by_checked.find(checked);
            if (known == expected_by_checked.end())
                known = expected_by_checked
                            .emplace(checked, hybrid::model::count_plans(g, in.horizon, passes<D>(in, g, checked)))
                            .first;
            const std::uint64_t expected = known->second;
            std::set<std::string> plans;
            bool refused = false;
            [&] {
                const auto planner = hybrid::make_planner<D>(in, choices);
                INFO("spec " << spec);
                hybrid::solve_result r;
                try {
                    r = planner->solve({.mode = hybrid::mode::all, .max_plans = 100000, .timeout = 60});
                } catch (const hybrid::usage_error& e) { // Pre on a space above pre_limit: refused by design
                    REQUIRE_THAT(e.what(), Catch::Contains("more than the limit of"));
                    refused = true;
                    return;
                }
                REQUIRE_FALSE(r.stats.timed_out);
                REQUIRE(r.stats.plans == r.plans.size());
                for (const auto& p : r.plans) {
                    REQUIRE_FALSE(planner->validate(p, false));
                    plans.insert(hybrid::canonical(planner->problem(), p));
                }
                REQUIRE(plans.size() == r.plans.size()); // no plan twice
            }();
            if (refused) continue;
            INFO("spec " << spec);
            REQUIRE(plans.size() == expected);
            ++compared;
            with_plans += !plans.empty();
        }
    }
    REQUIRE(valid == wanted);
    CHECK(compared >= 40 * wanted); // most specs plan (the refused ones are the exception)
    CHECK(with_plans > 0);
}

inline nlohmann::json random_cell(std::mt19937_64& rng, int width, int height) {
    return {static_cast<int>(rng() % width), static_cast<int>(rng() % height)};
}

} // namespace reliability
