// A step without an action is a no-op step when the step rules allow it: the
// encoding, the simulator, the validator, the breadth-first count and every
// strategy agree on the tutorial domain with its one-action-per-step rules,
// with at most one action per step (empty steps allowed), and with no step
// rules at all (any set of actions, the empty one included).
#include <catch2/catch.hpp>

#include "support/every_strategy.hpp"
#include "tutorial/fetch.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace empty_steps_test {
namespace {

/// The tutorial domain with at most one action per step, and no lower bound.
struct at_most_one_per_step : fetch::domain {
    static void step_rules(auto& s) { s.at_most_one(s.all_actions()); }
};

/// The tutorial domain without step rules.
struct no_step_rules {
    using instance = fetch::instance;
    using fluents = fetch::domain::fluents;
    using actions = fetch::domain::actions;
    using checks = fetch::domain::checks;
    static void initial(auto& s) { fetch::domain::initial(s); }
    static void goal(auto& g) { fetch::domain::goal(g); }
};

fetch::instance readme_instance() { // the README's and the tutorial's
    fetch::instance in;
    in.width = 4, in.height = 3;
    in.base = in.cell(0, 1), in.hand = in.cell(1, 1), in.cup = in.cell(2, 1), in.goal = in.cell(3, 1);
    in.horizon = 7;
    return in;
}

fetch::instance small_instance() {
    fetch::instance in;
    in.width = 3, in.height = 1;
    in.base = 0, in.hand = 1, in.cup = 1, in.goal = 2;
    in.arm_max = 1.2;
    return in;
}

} // namespace

TEST_CASE("empty steps: Interleaved's plans with at most one action per step are all valid") {
    const auto in = readme_instance();
    hybrid::planner<at_most_one_per_step, hybrid::Interleaved<fetch::arm_reach>> planner(in);
    auto r = planner.solve({.mode = hybrid::mode::all});
    std::size_t with_empty = 0, refused = 0;
    for (const auto& p : r.plans) {
        with_empty += std::any_of(p.steps.begin(), p.steps.end(), [](const auto& s) { return s.empty(); });
        refused += planner.validate(p).has_value();
    }
    CHECK(refused == 0);
    CHECK(with_empty > 0); // the no-op steps are there, and accepted
    const auto& g = planner.problem();
    CHECK(r.plans.size() ==
          hybrid::model::count_plans(g, in.horizon, test_support::passes_checks<at_most_one_per_step>(in, g)));
}

TEST_CASE("empty steps: no-op steps count as steps, so plans of every shorter makespan reappear padded") {
    const auto in = small_instance();
    const auto g = hybrid::model::lower<at_most_one_per_step>(in);
    const auto strict = hybrid::model::lower<fetch::domain>(in);
    // Padding a plan of makespan m with n - m no-op steps, anywhere: with one action
    // per step or none, the plans of makespan n are the strict plans of makespan m
    // with C(n, m) ways to place their steps.
    auto binomial = [](int n, int k) {
        std::uint64_t b = 1;
        for (int i = 1; i <= k; ++i) b = b * (n - k + i) / i;
        return b;
    };
    for (int n = 0; n <= 6; ++n) {
        std::uint64_t padded = 0;
        for (int m = 0; m <= n; ++m) padded += binomial(n, m) * hybrid::model::count_plans(strict, m);
        CAPTURE(n);
        CHECK(hybrid::model::count_plans(g, n) == padded);
    }
}

TEST_CASE("empty steps: every strategy against breadth-first search, with and without step rules") {
    SECTION("one action per step (the tutorial's rules)") {
        auto [feasible, candidates] = test_support::check_every_strategy<fetch::domain>(readme_instance(), 7);
        CHECK(feasible > 0);
        CHECK(feasible < candidates);
    }
    SECTION("at most one action per step") {
        auto [feasible, candidates] = test_support::check_every_strategy<at_most_one_per_step>(readme_instance(), 7);
        CHECK(feasible > 0);
        CHECK(feasible < candidates);
    }
    SECTION("no step rules") {
        for (int n = 3; n <= 5; ++n) {
            auto [feasible, candidates] = test_support::check_every_strategy<no_step_rules>(small_instance(), n);
            CHECK(feasible > 0);
            CHECK(feasible < candidates);
        }
    }
}

} // namespace empty_steps_test
