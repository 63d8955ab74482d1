// Faults in user checks: a check that throws is reported as a hybrid::check_error naming
// the check and its input, under every strategy; a slow check does not break the time
// limit by more than one call of the check, in the search and in Pre's precomputation.
#include <catch2/catch.hpp>

#include <chrono>

#include <hybrid/dispatch.hpp>

#include "reliability/faulty_domain.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace check_faults_test {
namespace {

faulty::instance with(faulty::fault f, double sleep_seconds = 0) {
    faulty::instance in;
    in.cells = 4; // 16 inputs: Pre's precomputation of a slow check outlasts the limit
    in.horizon = 4;
    in.behaviour = f;
    in.sleep_seconds = sleep_seconds;
    return in;
}

template <class F> auto with_spec(const std::string& spec, F&& f) {
    return hybrid::with_planner<faulty::domain>(
        hybrid::parse_strategy_spec(spec, hybrid::check_names<faulty::domain>()), f);
}

} // namespace

TEST_CASE("a check that throws is a check_error naming the check, its input and the cause", "[reliability][faults]") {
    for (const char* spec :
         {"probe=pre", "probe=int", "probe=int-la", "probe=filt", "probe=repl", "probe=repl-inc", "probe=repl-batch"}) {
        INFO(spec);
        with_spec(spec, [&]<class P>(P*) {
            const P planner(with(faulty::fault::throws));
            try {
                planner.solve({.mode = hybrid::mode::all});
                FAIL("no check_error");
            } catch (const hybrid::check_error& e) {
                const std::string what = e.what();
                CHECK_THAT(what, Catch::StartsWith("check 'probe' threw on object 0, input (on(0)=1"));
                CHECK_THAT(what, Catch::EndsWith(": probe sensor offline"));
            }
        });
    }
}

TEST_CASE("a check that is not checked never runs, so its faults do not matter", "[reliability][faults]") {
    with_spec("probe=none", [&]<class P>(P*) {
        const P planner(with(faulty::fault::throws));
        CHECK(planner.solve({.mode = hybrid::mode::all}).stats.plans > 0);
    });
}

TEST_CASE("a slow check: the time limit holds to within one call of the check", "[reliability][faults][limits]") {
    using clock = std::chrono::steady_clock;
    const double call = 0.05, timeout = 0.3;
    for (const char* spec : {"probe=pre", "probe=int", "probe=filt", "probe=repl"}) {
        INFO(spec);
        with_spec(spec, [&]<class P>(P*) {
            const P planner(with(faulty::fault::sleeps, call));
            const auto t0 = clock::now();
            const auto r = planner.solve({.mode = hybrid::mode::all, .timeout = timeout});
            const double wall = std::chrono::duration<double>(clock::now() - t0).count();
            CHECK(r.stats.timed_out);
            CHECK(r.stats.time_all <= timeout + call + 0.05);
            CHECK(wall <= timeout + call + 0.05);
            CHECK(r.stats.ll_count >= 3); // it did run the check until the limit
        });
    }
}

} // namespace check_faults_test
