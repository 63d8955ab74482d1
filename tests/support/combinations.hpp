#pragma once
// Every strategy combination on one instance, and the properties that must
// hold across them: the same feasible plans whatever the strategies (for the
// same set of checked checks), every plan valid, Pre and Interleaved without
// infeasible candidates, Filter's infeasible count = candidates − feasible.
#include <map>
#include <string>

#include <catch2/catch.hpp>

#include "support/planning.hpp"

namespace test_support {

/// The specs that leave check k unchecked: which checks are on, as a bit mask.
inline unsigned checked_mask(const std::vector<hybrid::strategy_choice>& c) {
    unsigned m = 0;
    for (std::size_t k = 0; k < c.size(); ++k)
        if (c[k].kind != hybrid::strategy_kind::none) m |= 1u << k;
    return m;
}

/// Runs every combination with ALL; checks the properties; returns the
/// feasible count with every check on, and the candidates (every check off).
template <class D>
std::pair<std::uint64_t, std::uint64_t>
check_all_combinations(const typename D::instance& in, hybrid::solve_options opt = {.mode = hybrid::mode::all}) {
    const auto names = hybrid::check_names<D>();
    std::map<std::string, run_result> runs;
    std::map<std::string, std::vector<hybrid::strategy_choice>> choices;
    for (const auto& spec : all_specs<D>()) {
        CAPTURE(spec);
        std::vector<hybrid::strategy_choice> c;
        try {
            c = hybrid::parse_strategy_spec(spec, names);
        } catch (const hybrid::input_error& e) {
            CHECK_THAT(e.what(), Catch::Contains("same mode")); // two Replan modes: refused
            continue;
        }
        try {
            runs[spec] = run_spec<D>(in, spec, opt);
            choices[spec] = c;
        } catch (const hybrid::usage_error& e) {
            CHECK_THAT(e.what(), Catch::Contains("Pre on check")); // an input space too large for Pre
        }
    }
    // Per set of checked checks, one feasible set.
    std::map<unsigned, std::set<std::string>> feasible;
    for (const auto& [spec, r] : runs) {
        CAPTURE(spec);
        CHECK(r.plan_set().size() == r.plans.size());
        CHECK(r.stats.plans == r.plans.size());
        CHECK_FALSE(r.stats.timed_out);
        auto m = checked_mask(choices[spec]);
        if (m == (1u << names.size()) - 1) CHECK(r.invalid.empty());
        auto [it, fresh] = feasible.emplace(m, r.plan_set());
        if (!fresh) CHECK(r.plan_set() == it->second);
    }
    for (const auto& [spec, r] : runs) {
        CAPTURE(spec);
        const auto& c = choices[spec];
        bool post = false, replan = false;
        auto unfiltered = c;
        for (auto& x : unfiltered) {
            post = post || x.kind == hybrid::strategy_kind::filter || x.kind == hybrid::strategy_kind::replan;
            replan = replan || x.kind == hybrid::strategy_kind::replan;
            if (x.kind == hybrid::strategy_kind::filter) x = {};
        }
        if (!post) CHECK(r.stats.infeasible_all == 0);
        if (post && !replan && feasible.count(checked_mask(unfiltered)))
            CHECK(r.stats.infeasible_all == feasible[checked_mask(unfiltered)].size() - r.plans.size());
    }
    const unsigned all = (1u << names.size()) - 1;
    REQUIRE(feasible.count(all));
    REQUIRE(feasible.count(0));
    return {feasible[all].size(), feasible[0].size()};
}

} // namespace test_support
