// Model enumeration (sat/enumerate.hpp) against brute-force counts.
#include <catch2/catch.hpp>

#include <set>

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

TEST_CASE("without a projection, blocks are decision nogoods that hold under the assumptions", "[sat][enumerate]") {
    std::mt19937_64 rng(80);
    for (int round = 0; round < 100; ++round) {
        const int n = 6 + static_cast<int>(rng() % 6);
        const clause_list f = random_formula(rng, n, n, 2, 4);
        const std::vector<lit> assumptions{lit::make(0, rng() & 1)};
        solver<> s;
        load(s, f, n);
        clause_list with = f;
        with.push_back({assumptions[0]});
        const std::uint64_t under = s.enumerate(
            {}, 0, [](const solver<>&) { return true; }, assumptions);
        CHECK(under == brute_force_count(with, n, (1u << n) - 1));
        // Each block names the assumption, so the models outside it remain.
        CHECK(under + s.count_models({}) == brute_force_count(f, n, (1u << n) - 1));
    }
}

namespace {
/// Enumerates inside one solve, as the planner does: each total assignment is
/// recorded and refused with its decision nogood.
struct enumerate_in_search {
    std::vector<std::vector<lbool>> models;
    std::vector<lit> nogood;
    template <class S> bool check_model(S& s) {
        std::vector<lbool> m;
        for (var v = 0; v < s.num_vars(); ++v) m.push_back(s.value(v));
        models.push_back(std::move(m));
        s.decision_nogood(nogood);
        s.add_clause_during_search(nogood, clause_kind::permanent);
        return false;
    }
};
} // namespace

TEST_CASE("decision nogoods inside the search visit every model once", "[sat][enumerate]") {
    std::mt19937_64 rng(81);
    for (int round = 0; round < 200; ++round) {
        const int n = 1 + static_cast<int>(rng() % 14);
        const clause_list f = random_formula(rng, n, static_cast<int>(rng() % (3 * n + 1)), 1, 5);
        enumerate_in_search p;
        solver<enumerate_in_search> s(p);
        load(s, f, n);
        INFO("round " << round << " n " << n);
        CHECK(s.solve() == result::unsat);
        CHECK(p.models.size() == brute_force_count(f, n, (1u << n) - 1));
        std::set<std::vector<lbool>> distinct(p.models.begin(), p.models.end());
        CHECK(distinct.size() == p.models.size());
        for (const auto& m : p.models) CHECK(satisfies(f, m));
    }
}

} // namespace enumerate_test
