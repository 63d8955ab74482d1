// Every strategy combination (8 choices per check, through with_planner and
// parse_strategy_spec) on the toy and tutorial domains and on every tiny
// instance: identical feasible sets, valid plans, the reference counts.
#include <catch2/catch.hpp>

#include <hybrid/model/explore.hpp>

#include "legged/domain.hpp"
#include "legged/planners.hpp"
#include "legged/load.hpp"
#include "manipulation/domain.hpp"
#include "manipulation/planners.hpp"
#include "manipulation/load.hpp"
#include "support/combinations.hpp"
#include "support/toy_planners.hpp"
#include "tutorial/fetch.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace combinations_test {
using test_support::check_all_combinations;
using test_support::expected;

TEST_CASE("every combination on the toy domain") {
    toy::instance in{.cells = 3, .horizon = 5, .max_on = 3, .forbidden = 1}; // glare fails, power passes
    auto g = hybrid::model::lower<toy::domain>(in);
    auto [feasible, candidates] = check_all_combinations<toy::domain>(in);
    CHECK(candidates == hybrid::model::count_plans(g, in.horizon));
    std::vector<int> v;
    CHECK(feasible == hybrid::model::count_plans(g, in.horizon, [&](const auto& s) {
              for (const auto& c : g.checks) {
                  if (!hybrid::model::applies(c, s)) continue;
                  hybrid::model::read_inputs(c, s, v);
                  if (!hybrid::model::evaluate_check<toy::domain>(in, c.kind, c.object, v)) return false;
              }
              return true;
          }));
    CHECK(feasible > 0);
    CHECK(feasible < candidates);
}

TEST_CASE("every combination on the tutorial domain") {
    fetch::instance in;
    in.width = 3, in.height = 2;
    in.base = in.cell(0, 0), in.hand = in.cell(1, 0), in.cup = in.cell(1, 1), in.goal = in.cell(2, 1);
    in.horizon = 6;
    auto g = hybrid::model::lower<fetch::domain>(in);
    auto [feasible, candidates] = check_all_combinations<fetch::domain>(in);
    CHECK(candidates == hybrid::model::count_plans(g, in.horizon));
    CHECK(feasible > 0);
    CHECK(feasible < candidates);
}

namespace {
void check_tiny_legged(const std::string& f) {
    CAPTURE(f);
    auto [feasible, candidates] = check_all_combinations<legged::domain>(legged::load_instance(f));
    CHECK(feasible == expected(f).at("plans").get<std::uint64_t>());
    CHECK(candidates == expected(f).at("candidates").get<std::uint64_t>());
}
} // namespace

// tl-01 and tl-03 (tens of candidates) run by default; the others (hundreds
// of candidates, and Pre on a 4x4 L_bal space of 2^24 inputs) take minutes.
TEST_CASE("every combination on the tiny legged instances tl-01, tl-03") {
    for (const char* name : {"tl-01", "tl-03"})
        check_tiny_legged(test_support::reference_file(std::string("tiny/") + name + ".json"));
}

TEST_CASE("every combination on the tiny legged instances tl-02, tl-04, tl-05", "[.slow]") {
    for (const char* name : {"tl-02", "tl-04", "tl-05"})
        check_tiny_legged(test_support::reference_file(std::string("tiny/") + name + ".json"));
}

TEST_CASE("every combination on the tiny manipulation instances") {
    for (const auto& f : test_support::instance_files(test_support::reference_file("tiny"), "manipulation")) {
        CAPTURE(f);
        auto [feasible, candidates] = check_all_combinations<manipulation::domain>(manipulation::load_instance(f));
        CHECK(feasible == expected(f).at("plans").get<std::uint64_t>());
        CHECK(candidates == expected(f).at("candidates").get<std::uint64_t>());
    }
}

} // namespace combinations_test
