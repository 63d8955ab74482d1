// The manipulation benchmark instances: for every instance and the
// configurations of the paper (FILT, REPL, PRE, INT) the
// feasible plans equal shared/instances/expected.json and each validates; the
// incremental horizon finds the instance's smallest makespan; the slack
// instances give their exact counts with INT. Runs measured over ~20 s are
// tagged [.slow]: hidden from the default run, run by their own ctest entry
// labelled slow.
#include <catch2/catch.hpp>

#include "manipulation/domain.hpp"
#include "manipulation/load.hpp"
#include "support/planning.hpp"

using namespace hybrid;
using test_support::expected;
using test_support::shared;

namespace {
/// Checks ALL with `spec` on `file`: the count of expected.json (10000 when capped), valid plans.
void check_all(const std::string& file, const std::string& spec) {
    CAPTURE(file, spec);
    auto ref = expected(file);
    auto r = test_support::run_spec<manipulation::domain>(manipulation::load_instance(file), spec, {.mode = mode::all, .max_plans = 10000});
    CHECK_FALSE(r.stats.timed_out);
    CHECK(r.plans.size() == (ref.at("capped").get<bool>() ? 10000 : ref.at("plans").get<std::uint64_t>()));
    CHECK(r.plan_set().size() == r.plans.size());
    CHECK(r.invalid.empty());
    CHECK(r.stats.horizon == ref.at("horizon").get<int>());
}
void check_first(const std::string& file, const std::string& spec) {
    CAPTURE(file, spec);
    auto r = test_support::run_spec<manipulation::domain>(manipulation::load_instance(file), spec, {.mode = mode::first});
    CHECK(r.plans.size() == 1);
    CHECK(r.invalid.empty());
}
std::string instance(const std::string& name) { return shared("instances/manipulation/" + name + ".json"); }
} // namespace

TEST_CASE("manipulation: ALL on every instance with PRE and INT") {
    for (const char* name : {"rm-01", "rm-02", "rm-03", "rm-04", "rm-05"})
        for (const char* spec : {"all=int", "all=pre"}) check_all(instance(name), spec);
}

TEST_CASE("manipulation: ALL with FILT and REPL on the small instances") {
    for (const char* name : {"rm-01", "rm-02"})
        for (const char* spec : {"all=filt", "all=repl"}) check_all(instance(name), spec);
}

TEST_CASE("manipulation: FIRST with FILT and REPL on the larger instances") {
    for (const char* name : {"rm-03", "rm-04", "rm-05"})
        for (const char* spec : {"all=filt", "all=repl"}) check_first(instance(name), spec);
}

TEST_CASE("manipulation: ALL with FILT and REPL on the larger instances", "[.slow]") {
    for (const char* name : {"rm-03", "rm-04", "rm-05"})
        for (const char* spec : {"all=filt", "all=repl"}) check_all(instance(name), spec);
}

TEST_CASE("manipulation: the incremental horizon is the smallest makespan") {
    for (const char* name : {"rm-01", "rm-02", "rm-03", "rm-04", "rm-05"}) {
        auto f = instance(name);
        CAPTURE(f);
        int ref = expected(f).at("min_makespan").get<int>();
        auto r = test_support::run_spec<manipulation::domain>(manipulation::load_instance(f), "all=int",
                                                              {.mode = mode::first, .incremental_max = ref + 2});
        CHECK(r.stats.horizon == ref);
        CHECK(r.plans.size() == 1);
        CHECK(r.invalid.empty());
    }
}

TEST_CASE("manipulation: the slack instances with INT", "[.slow]") {
    for (const auto& f : test_support::instance_files("slack", "manipulation")) check_all(f, "all=int");
}
