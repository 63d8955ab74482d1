// A check that gives two answers for one input is caught in debug builds: the check
// cache recomputes every 64th cache hit when NDEBUG is not defined (check_cache.hpp).
// This translation unit is compiled as a debug build whatever the build type.
#undef NDEBUG
#include <catch2/catch.hpp>

#include <hybrid/dispatch.hpp>

#include "reliability/faulty_domain.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace inconsistent_check_debug_test {
TEST_CASE("debug builds: a check with two answers for one input is a check_error", "[reliability][faults]") {
    faulty::instance in;
    in.behaviour = faulty::fault::flips;
    in.horizon = 6;
    for (const char* spec : {"probe=int", "probe=filt"}) {
        INFO(spec);
        const auto choices = hybrid::parse_strategy_spec(spec, hybrid::check_names<faulty::domain>());
        hybrid::with_planner<faulty::domain>(choices, [&]<class P>(P*) {
            const P planner(in);
            REQUIRE_THROWS_WITH(
                planner.solve({.mode = hybrid::mode::all}),
                Catch::StartsWith("check 'probe' gave two different answers for object 0, input (on(0)="));
        });
    }
}

TEST_CASE("debug builds: a consistent check passes the recomputation", "[reliability][faults]") {
    faulty::instance in;
    in.horizon = 6;
    const auto choices = hybrid::parse_strategy_spec("probe=int", hybrid::check_names<faulty::domain>());
    hybrid::with_planner<faulty::domain>(choices, [&]<class P>(P*) {
        const auto r = P(in).solve({.mode = hybrid::mode::all});
        CHECK(r.stats.checks[0].cache_hits >= 64); // the recomputation did run
        CHECK(r.stats.plans > 0);
    });
}

} // namespace inconsistent_check_debug_test
