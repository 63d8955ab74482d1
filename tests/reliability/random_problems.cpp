// Differential test over random ground problems (support/random_domain.hpp):
// random actions, preconditions, conditional effects, step rules or none, random
// check tables. Every strategy (none, pre, int, int-la, filt, repl, repl-inc,
// repl-batch) in ALL mode must give exactly the plans breadth-first search
// counts, each valid for the validator and read back from its canonical text;
// all strategies that check give the same set. Fixed seeds; more under [slow].
#include <catch2/catch.hpp>

#include "support/every_strategy.hpp"
#include "support/random_domain.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace random_problems_test {
namespace {

struct tally {
    int instances = 0, with_step_rules = 0, with_plans = 0, with_refuted = 0, with_empty_steps = 0;
    std::uint64_t candidates = 0;
};

/// Runs every strategy on the random instances of seeds [first, last) whose
/// candidate count is small enough to enumerate.
tally run_seeds(std::uint32_t first, std::uint32_t last) {
    tally t;
    for (std::uint32_t seed = first; seed < last; ++seed) {
        const auto in = random_domain::random_instance(seed);
        const auto g = hybrid::model::lower<random_domain::domain>(in);
        const std::uint64_t all = hybrid::model::count_plans(g, in.horizon);
        if (all > 400) continue;
        t.candidates += all;
        CAPTURE(seed);
        auto [feasible, candidates] = test_support::check_every_strategy<random_domain::domain>(in, in.horizon);
        ++t.instances;
        t.with_step_rules += in.step_rules;
        t.with_plans += feasible > 0;
        t.with_refuted += feasible < candidates;
        // Whether empty steps occur among the candidates: a plan padded by a no-op step.
        hybrid::planner<random_domain::domain> relaxed(in);
        for (const auto& p : relaxed.solve({.mode = hybrid::mode::all, .max_plans = 1000}).plans)
            if (std::any_of(p.steps.begin(), p.steps.end(), [](const auto& s) { return s.empty(); })) {
                ++t.with_empty_steps;
                break;
            }
    }
    return t;
}

} // namespace

TEST_CASE("random ground problems: every strategy against breadth-first search") {
    const tally t = run_seeds(1, 201);
    // The draw covers the shapes it is meant to: not only trivial instances.
    CHECK(t.instances >= 150);
    CHECK(t.with_step_rules >= 50);
    CHECK(t.instances - t.with_step_rules >= 50);
    CHECK(t.with_plans >= 50);
    CHECK(t.with_refuted >= 25);
    CHECK(t.with_empty_steps >= 50);
}

TEST_CASE("random ground problems, more seeds", "[.slow]") {
    const tally t = run_seeds(1000, 3000);
    CHECK(t.instances >= 1500);
}

} // namespace random_problems_test
