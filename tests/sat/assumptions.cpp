// Assumptions (sat/assumptions.hpp): answers under assumptions agree with brute force,
// and every failed-assumption set is a subset of the assumptions that is unsat alone.
#include <catch2/catch.hpp>

#include "sat/internals.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace assumptions_test {
using namespace sat_test;

TEST_CASE("a simple failed assumption set", "[sat][assumptions]") {
    solver<> s;
    s.add_clause({L(-1), L(2)});
    s.add_clause({L(-2), L(-3)});
    const std::vector<lit> assumptions{L(4), L(1), L(5), L(3)};
    REQUIRE(s.solve(assumptions) == result::unsat);
    auto failed = s.failed_assumptions();
    std::sort(failed.begin(), failed.end());
    CHECK(failed == std::vector<lit>{L(1), L(3)});
    CHECK(s.okay());
    CHECK(s.solve() == result::sat);
    const std::vector<lit> contradictory{L(1), L(-1)};
    REQUIRE(s.solve(contradictory) == result::unsat);
    CHECK(s.failed_assumptions().size() == 2);
}

TEST_CASE("random formulas under random assumptions", "[sat][assumptions]") {
    std::mt19937_64 rng(31);
    int failed_sets = 0;
    for (int round = 0; round < 600; ++round) {
        const int n = 3 + static_cast<int>(rng() % 10);
        const clause_list f = random_formula(rng, n, 2 * n, 2, 3);
        config c;
        c.restarts = round % 2 ? restart_policy::luby : restart_policy::glucose;
        c.luby_unit = 3;
        solver<> s(c);
        load(s, f, n);
        for (int query = 0; query < 5; ++query) {
            std::vector<lit> assumptions;
            const int k = static_cast<int>(rng() % 5);
            for (int i = 0; i < k; ++i)
                assumptions.push_back(lit::make(static_cast<var>(rng() % static_cast<unsigned>(n)), rng() & 1));
            clause_list with = f;
            for (lit a : assumptions) with.push_back({a});
            const bool expected = brute_force_sat(with, n);
            const result r = s.solve(assumptions);
            REQUIRE(r == (expected ? result::sat : result::unsat));
            if (r == result::sat) {
                REQUIRE(satisfies(with, s.model()));
                continue;
            }
            if (!s.okay()) break; // unsat without assumptions
            const std::vector<lit> failed = s.failed_assumptions();
            for (lit l : failed) REQUIRE(std::find(assumptions.begin(), assumptions.end(), l) != assumptions.end());
            clause_list only = f;
            for (lit a : failed) only.push_back({a});
            REQUIRE_FALSE(brute_force_sat(only, n));
            REQUIRE(s.solve(failed) == result::unsat);
            ++failed_sets;
        }
    }
    CHECK(failed_sets > 200);
}

} // namespace assumptions_test
