// The tutorial example (examples/tutorial/main.cpp runs as example.tutorial):
// its planner finds plans, each validates, and Filter finds the same ones.
#include <catch2/catch.hpp>

#include "support/planning.hpp"
#include "tutorial/fetch.hpp"

TEST_CASE("tutorial: the example's planner gives valid plans") {
    fetch::instance in;
    in.width = 4, in.height = 3;
    in.base = in.cell(0, 1), in.hand = in.cell(1, 1), in.cup = in.cell(2, 1), in.goal = in.cell(3, 1);
    in.horizon = 7;
    hybrid::planner<fetch::domain, hybrid::Interleaved<fetch::arm_reach>> planner(in);
    auto r = planner.solve({.mode = hybrid::mode::all});
    REQUIRE(r.stats.plans > 0);
    for (const auto& p : r.plans) CHECK_FALSE(planner.validate(p));
    auto filtered = test_support::run_spec<fetch::domain>(in, "reach=filt", {.mode = hybrid::mode::all});
    CHECK(filtered.plans.size() == r.plans.size());
    CHECK(filtered.invalid.empty());
}
