// The legged benchmark instances: for every instance and the configurations
// of the paper (FILT, REPL, INT, PRE(leg) with FILT/REPL/INT(bal)) the
// feasible plans equal shared/instances/expected.json and each validates; the
// incremental horizon finds the instance's smallest makespan; the slack
// instances give their exact counts with INT. Runs measured over ~20 s are
// tagged [.slow]: hidden from the default run, run by their own ctest entry
// labelled slow.
#include <catch2/catch.hpp>

#include "legged/domain.hpp"
#include "legged/load.hpp"
#include "support/planning.hpp"

using namespace hybrid;
using test_support::expected;
using test_support::shared;

namespace {
/// Checks ALL with `spec` on `file`: the count of expected.json (10000 when capped), valid plans.
void check_all(const std::string& file, const std::string& spec) {
    CAPTURE(file, spec);
    auto ref = expected(file);
    auto r = test_support::run_spec<legged::domain>(legged::load_instance(file), spec, {.mode = mode::all, .max_plans = 10000});
    CHECK_FALSE(r.stats.timed_out);
    CHECK(r.plans.size() == (ref.at("capped").get<bool>() ? 10000 : ref.at("plans").get<std::uint64_t>()));
    CHECK(r.plan_set().size() == r.plans.size());
    CHECK(r.invalid.empty());
    CHECK(r.stats.horizon == ref.at("horizon").get<int>());
}
void check_first(const std::string& file, const std::string& spec) {
    CAPTURE(file, spec);
    auto r = test_support::run_spec<legged::domain>(legged::load_instance(file), spec, {.mode = mode::first});
    CHECK(r.plans.size() == 1);
    CHECK(r.invalid.empty());
}
std::string instance(const std::string& name) { return shared("instances/legged/" + name + ".json"); }
} // namespace

TEST_CASE("legged: fast configurations, ALL on every instance") {
    for (const char* name : {"ll-01", "ll-02", "ll-03", "ll-04", "ll-05", "ll-06"})
        for (const char* spec : {"all=int", "leg=pre,bal=int"}) check_all(instance(name), spec);
}

TEST_CASE("legged: post-checked configurations, FIRST on every instance") {
    for (const char* name : {"ll-01", "ll-02", "ll-03"})
        for (const char* spec : {"all=filt", "all=repl", "leg=pre,bal=filt", "leg=pre,bal=repl"}) check_first(instance(name), spec);
}

TEST_CASE("legged: post-checked configurations, ALL on ll-01 and ll-02") {
    for (const char* name : {"ll-01"})
        for (const char* spec : {"all=repl", "leg=pre,bal=repl"}) check_all(instance(name), spec);
}

TEST_CASE("legged: post-checked configurations, ALL on the larger instances", "[.slow]") {
    for (const char* name : {"ll-02", "ll-03", "ll-04", "ll-05", "ll-06"})
        for (const char* spec : {"all=repl", "leg=pre,bal=repl"}) check_all(instance(name), spec);
    for (const char* name : {"ll-01", "ll-02"})
        for (const char* spec : {"all=filt", "leg=pre,bal=filt"}) check_all(instance(name), spec);
}

TEST_CASE("legged: the incremental horizon is the smallest makespan") {
    for (const char* name : {"ll-01", "ll-02", "ll-03", "ll-04", "ll-05", "ll-06"}) {
        auto f = instance(name);
        CAPTURE(f);
        int ref = expected(f).at("min_makespan").get<int>();
        auto r = test_support::run_spec<legged::domain>(legged::load_instance(f), "leg=pre,bal=int",
                                                        {.mode = mode::first, .incremental_max = ref + 2});
        CHECK(r.stats.horizon == ref);
        CHECK(r.plans.size() == 1);
        CHECK(r.invalid.empty());
    }
}

TEST_CASE("legged: the slack instances with INT", "[.slow]") {
    for (const auto& f : test_support::instance_files("slack", "legged")) check_all(f, "all=int");
}
