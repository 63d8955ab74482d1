// Every error of the strategy spec and of the run-time dispatch names what is wrong
// (the loaders' and the DIMACS reader's are covered by tests/examples and tests/sat;
// the faults of checks by check_faults.cpp).
#include <catch2/catch.hpp>

#include <hybrid/dispatch.hpp>

#include "support/toy_planners.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace error_messages_test {
namespace {
const std::vector<std::string> checks{"leg", "bal"};
}

TEST_CASE("strategy spec errors name the offending part", "[reliability][errors]") {
    using Catch::Matchers::Equals;
    CHECK_THROWS_WITH(hybrid::parse_strategy_spec("", checks), Equals("empty strategy assignment (e.g. all=int)"));
    CHECK_THROWS_WITH(hybrid::parse_strategy_spec("leg", checks), Equals("'leg' is not CHECK=STRATEGY"));
    CHECK_THROWS_WITH(hybrid::parse_strategy_spec("=int", checks), Equals("'=int' is not CHECK=STRATEGY"));
    CHECK_THROWS_WITH(hybrid::parse_strategy_spec("leg=", checks), Equals("'leg=' is not CHECK=STRATEGY"));
    CHECK_THROWS_WITH(hybrid::parse_strategy_spec("leg=int,", checks), Equals("'' is not CHECK=STRATEGY"));
    CHECK_THROWS_WITH(
        hybrid::parse_strategy_spec("leg=fast", checks),
        Equals("unknown strategy 'fast' (known: none, pre, int, int-la, filt, repl, repl-inc, repl-batch)"));
    CHECK_THROWS_WITH(hybrid::parse_strategy_spec("arm=int", checks),
                      Equals("the domain has no check 'arm' (its checks: leg, bal)"));
    CHECK_THROWS_WITH(hybrid::parse_strategy_spec("leg=int,leg=pre", checks),
                      Equals("check 'leg' is given two strategies"));
    CHECK_THROWS_WITH(hybrid::parse_strategy_spec("leg=repl,bal=repl-inc", checks),
                      Equals("all Replan checks must use the same mode (repl, repl-inc or repl-batch)"));
    CHECK_THROWS_AS(hybrid::parse_strategy_spec("leg=fast", checks), hybrid::input_error);
    // A library call's message does not speak of a command-line flag; the tool adds it.
    for (const char* spec : {"", "leg", "leg=fast", "arm=int", "leg=int,leg=pre", "leg=repl,bal=repl-inc"}) {
        CAPTURE(spec);
        try {
            hybrid::parse_strategy_spec(spec, checks);
            FAIL("accepted");
        } catch (const hybrid::input_error& e) {
            CHECK_THAT(e.what(), !Catch::StartsWith("-"));
        }
    }
}

TEST_CASE("with_planner refuses a choice list of the wrong length", "[reliability][errors]") {
    CHECK_THROWS_MATCHES(
        hybrid::with_planner<toy::domain>({hybrid::strategy_choice{}}, []<class P>(P*) {}), hybrid::usage_error,
        Catch::Matchers::Message("with_planner: one strategy choice per check of the domain is needed"));
}

} // namespace error_messages_test
