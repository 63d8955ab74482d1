// bench/label.hpp: the labels and SPECs derived from strategy tables.
#include <catch2/catch.hpp>

#include <hybrid/bench/label.hpp>
#include <hybrid/planner.hpp>

#include "legged/domain.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace label_test {
using namespace hybrid;

template <class... P> strategy::strategy_table table() { return planner<legged::domain, P...>::strategies(); }

TEST_CASE("one strategy on every check gives its name alone") {
    CHECK(bench::configuration_label(table<Filter<legged::leg_reach>, Filter<legged::balance>>()) == "FILT");
    CHECK(bench::configuration_label(
              table<Interleaved<legged::leg_reach, lookahead::on>, Interleaved<legged::balance, lookahead::on>>()) ==
          "INT-LA");
    CHECK(bench::configuration_label(
              table<Replan<legged::leg_reach, replan_mode::batch>, Replan<legged::balance, replan_mode::batch>>()) ==
          "REPL-BATCH");
}

TEST_CASE("mixed strategies are named per check, in check order") {
    CHECK(bench::configuration_label(table<Pre<legged::leg_reach>, Interleaved<legged::balance>>()) == "PRE+INT");
    CHECK(bench::configuration_label(table<Interleaved<legged::balance>, Pre<legged::leg_reach>>()) == "PRE+INT");
    CHECK(bench::configuration_label(table<Replan<legged::balance>>()) == "NONE+REPL");
}

TEST_CASE("the SPEC form names every check") {
    const std::vector<std::string> names{"leg", "bal"};
    CHECK(bench::configuration_spec(table<Pre<legged::leg_reach>, Interleaved<legged::balance>>(), names) ==
          "leg=pre,bal=int");
    CHECK(bench::configuration_spec(table<Replan<legged::leg_reach, replan_mode::incremental>,
                                          Replan<legged::balance, replan_mode::incremental>>(),
                                    names) == "leg=repl-inc,bal=repl-inc");
    CHECK(bench::configuration_spec(table<Filter<legged::balance>>(), names) == "leg=none,bal=filt");
}

} // namespace label_test
