// The manipulation benchmark instances: for every instance and the
// configurations of the paper (FILT, REPL, PRE, INT) the
// feasible plans equal the reference counts (tests/data/reference/expected.json) and each validates; the
// incremental horizon finds the instance's smallest makespan. Runs measured over
// ~20 s are tagged [.slow]: hidden from the default run, run by their own ctest
// entry labelled slow. The slack instances are tests/search/states.cpp's: there
// the SAT search's plans with INT equal the state-space search's with INT and Pre,
// whose counts equal the references.
#include <catch2/catch.hpp>

#include "manipulation/domain.hpp"
#include "manipulation/planners.hpp"
#include "manipulation/load.hpp"
#include "support/expected_plans.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace manipulation_plans_test {
using namespace hybrid;
using test_support::expected;
using test_support::instance_file;

namespace {
void check_all(const std::string& file, const std::string& spec) {
    test_support::check_all<manipulation::domain>(&manipulation::load_instance, file, spec);
}
void check_first(const std::string& file, const std::string& spec) {
    test_support::check_first<manipulation::domain>(&manipulation::load_instance, file, spec);
}
std::string instance(const std::string& name) { return instance_file("manipulation/" + name + ".json"); }
} // namespace

// Which runs go where was measured (Release, hybrid-plan): PRE and INT ALL take
// 0.03-0.7 s on rm-01..04 and about 1 s each on rm-05; REPL finds each plan within
// 0.6 s and all of them within 1.1 s on rm-01..04, 4.2 s on rm-05; FILT ALL takes
// 1.2 s on rm-02 (29 250 refuted candidates) but finds no plan of rm-01 within 20 s,
// so FILT runs FIRST on rm-02..05 only.
TEST_CASE("manipulation: ALL with PRE and INT on rm-01..rm-04") {
    for (const char* name : {"rm-01", "rm-02", "rm-03", "rm-04"})
        for (const char* spec : {"all=int", "all=pre"}) check_all(instance(name), spec);
}

TEST_CASE("manipulation: ALL with PRE, INT and REPL on rm-05", "[.slow]") {
    for (const char* spec : {"all=int", "all=pre", "all=repl"}) check_all(instance("rm-05"), spec);
}

TEST_CASE("manipulation: ALL with REPL on rm-01..rm-04, with FILT on rm-02") {
    for (const char* name : {"rm-01", "rm-02", "rm-03", "rm-04"}) check_all(instance(name), "all=repl");
    check_all(instance("rm-02"), "all=filt");
}

TEST_CASE("manipulation: FIRST with REPL on every instance and with FILT on rm-02..rm-05") {
    for (const char* name : {"rm-01", "rm-02", "rm-03", "rm-04", "rm-05"}) check_first(instance(name), "all=repl");
    for (const char* name : {"rm-02", "rm-03", "rm-04", "rm-05"}) check_first(instance(name), "all=filt");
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

} // namespace manipulation_plans_test
