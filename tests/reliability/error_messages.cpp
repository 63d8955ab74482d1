// Every error of the strategy spec and of the run-time dispatch names what is wrong
// (the loaders' and the DIMACS reader's are covered by tests/examples and tests/sat;
// the faults of checks by check_faults.cpp).
#include <catch2/catch.hpp>

#include <hybrid/dispatch.hpp>

#include "support/toy_domain.hpp"

namespace {
const std::vector<std::string> checks{"leg", "bal"};
}

TEST_CASE("strategy spec errors name the offending part", "[reliability][errors]") {
    using Catch::Matchers::Equals;
    CHECK_THROWS_WITH(hybrid::parse_strategy_spec("", checks), Equals("--strategy: empty strategy assignment (e.g. all=int)"));
    CHECK_THROWS_WITH(hybrid::parse_strategy_spec("leg", checks), Equals("--strategy: 'leg' is not CHECK=STRATEGY"));
    CHECK_THROWS_WITH(hybrid::parse_strategy_spec("=int", checks), Equals("--strategy: '=int' is not CHECK=STRATEGY"));
    CHECK_THROWS_WITH(hybrid::parse_strategy_spec("leg=", checks), Equals("--strategy: 'leg=' is not CHECK=STRATEGY"));
    CHECK_THROWS_WITH(hybrid::parse_strategy_spec("leg=int,", checks), Equals("--strategy: '' is not CHECK=STRATEGY"));
    CHECK_THROWS_WITH(hybrid::parse_strategy_spec("leg=fast", checks),
                      Equals("--strategy: unknown strategy 'fast' (known: none, pre, int, int-la, filt, repl, repl-inc, repl-batch)"));
    CHECK_THROWS_WITH(hybrid::parse_strategy_spec("arm=int", checks),
                      Equals("--strategy: the domain has no check 'arm' (its checks: leg, bal)"));
    CHECK_THROWS_WITH(hybrid::parse_strategy_spec("leg=int,leg=pre", checks),
                      Equals("--strategy: check 'leg' is given two strategies"));
    CHECK_THROWS_WITH(hybrid::parse_strategy_spec("leg=repl,bal=repl-inc", checks),
                      Equals("--strategy: all Replan checks must use the same mode (repl, repl-inc or repl-batch)"));
    CHECK_THROWS_AS(hybrid::parse_strategy_spec("leg=fast", checks), hybrid::input_error);
}

TEST_CASE("with_planner refuses a choice list of the wrong length", "[reliability][errors]") {
    CHECK_THROWS_MATCHES(hybrid::with_planner<toy::domain>({hybrid::strategy_choice{}}, []<class P>(P*) {}),
                         hybrid::usage_error,
                         Catch::Matchers::Message("with_planner: one strategy choice per check of the domain is needed"));
}
