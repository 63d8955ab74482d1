// Projected model enumeration (sat/enumerate.hpp) against brute-force counts.
#include <catch2/catch.hpp>

#include "sat/internals.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace enumerate_test {
using namespace sat_test;

TEST_CASE("model counts equal brute force, with and without projection", "[sat][enumerate]") {
    std::mt19937_64 rng(77);
    for (int round = 0; round < 300; ++round) {
        const int n = 1 + static_cast<int>(rng() % 16);
        const clause_list f = random_formula(rng, n, static_cast<int>(rng() % (3 * n + 1)), 1, 5);
        const bool project = round % 2;
        std::vector<var> projection;
        std::uint32_t mask = (1u << n) - 1;
        if (project) {
            mask = 0;
            for (var v = 0; v < n; ++v)
                if (rng() % 2) {
                    projection.push_back(v);
                    mask |= 1u << v;
                }
            if (projection.empty()) mask = (1u << n) - 1; // empty projection means all variables
        }
        const std::uint64_t expected = brute_force_count(f, n, mask);
        solver<> s;
        load(s, f, n);
        std::uint64_t seen = 0;
        const std::uint64_t count = s.enumerate(projection, 0, [&](const solver<>& m) {
            ++seen;
            REQUIRE(satisfies(f, m.model()));
            return true;
        });
        INFO("round " << round << " n " << n);
        REQUIRE(count == expected);
        REQUIRE(seen == expected);
    }
}

TEST_CASE("limits and early stops", "[sat][enumerate]") {
    std::mt19937_64 rng(78);
    for (int round = 0; round < 100; ++round) {
        const int n = 8 + static_cast<int>(rng() % 6);
        const clause_list f = random_formula(rng, n, n, 2, 4);
        const std::uint64_t total = brute_force_count(f, n, (1u << n) - 1);
        const std::uint64_t limit = 1 + rng() % 20;
        solver<> s;
        load(s, f, n);
        CHECK(s.count_models({}, limit) == std::min(limit, total));
        // The blocking clauses stay: counting again finds the rest.
        CHECK(s.count_models({}) == total - std::min(limit, total));

        solver<> t;
        load(t, f, n);
        std::uint64_t calls = 0;
        const std::uint64_t found = t.enumerate({}, 0, [&](const solver<>&) { return ++calls < 3; });
        CHECK(found == std::min<std::uint64_t>(3, total));
    }
}

TEST_CASE("enumeration under assumptions", "[sat][enumerate]") {
    std::mt19937_64 rng(79);
    for (int round = 0; round < 100; ++round) {
        const int n = 6 + static_cast<int>(rng() % 6);
        clause_list f = random_formula(rng, n, n, 2, 4);
        const std::vector<lit> assumptions{lit::make(0, rng() & 1), lit::make(1, rng() & 1)};
        const std::vector<var> projection{2, 3, 4, 5};
        solver<> s;
        load(s, f, n);
        const std::uint64_t count = s.enumerate(
            projection, 0, [](const solver<>&) { return true; }, assumptions);
        clause_list with = f;
        for (lit a : assumptions) with.push_back({a});
        CHECK(count == brute_force_count(with, n, 0b111100));
    }
}

} // namespace enumerate_test
