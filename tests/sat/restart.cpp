// Restarts (sat/restart.hpp): the Luby sequence, and both policies restart on a hard formula.
#include <catch2/catch.hpp>

#include "sat/internals.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace restart_test {
using namespace sat_test;

TEST_CASE("the Luby sequence", "[sat][restart]") {
    const double expected[] = {1, 1, 2, 1, 1, 2, 4, 1, 1, 2, 1, 1, 2, 4, 8,  1,
                               1, 2, 1, 1, 2, 4, 1, 1, 2, 1, 1, 2, 4, 8, 16, 1};
    for (std::int64_t i = 0; i < static_cast<std::int64_t>(std::size(expected)); ++i) CHECK(luby(2, i) == expected[i]);
}

TEST_CASE("luby restarts follow the schedule; glucose restarts happen", "[sat][restart]") {
    std::mt19937_64 rng(11);
    const clause_list f = random_formula(rng, 60, 256, 3, 3); // random 3-SAT near the threshold
    for (auto policy : {restart_policy::luby, restart_policy::glucose}) {
        config c;
        c.restarts = policy;
        c.luby_unit = 10;
        solver<> s(c);
        load(s, f, 60);
        s.solve();
        if (policy == restart_policy::luby) {
            // The conflicts up to the last restart are the first `restarts` Luby terms.
            std::uint64_t sum = 0;
            for (std::uint64_t i = 0; i < s.stats().restarts; ++i)
                sum += static_cast<std::uint64_t>(luby(2, static_cast<std::int64_t>(i)) * 10);
            CHECK(sum <= s.stats().conflicts);
            CHECK(sum + static_cast<std::uint64_t>(luby(2, static_cast<std::int64_t>(s.stats().restarts)) * 10) >=
                  s.stats().conflicts);
        }
        if (s.stats().conflicts > 500) CHECK(s.stats().restarts > 0);
    }
}

} // namespace restart_test
