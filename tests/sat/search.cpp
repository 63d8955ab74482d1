// The search (sat/search.hpp), differentially: the CNF corpus against its expected
// answers, thousands of random small formulas against an exhaustive check, every model
// against the clauses, incremental use, and the resource limits.
#include <catch2/catch.hpp>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "sat/internals.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace search_test {
using namespace sat_test;

TEST_CASE("the CNF corpus gives the expected answers", "[sat][search]") {
    const std::filesystem::path dir = std::filesystem::path(HYBRID_REFERENCE_DIR) / "cnf";
    std::ifstream expected_file(dir / "expected.json");
    REQUIRE(expected_file);
    const auto expected = nlohmann::json::parse(expected_file);
    int files = 0;
    for (const auto& [name, answer] : expected.items()) {
        // The two largest random instances take seconds each; the benchmark runs them.
        if (name.rfind("rand3-250", 0) == 0) continue;
        std::ifstream in(dir / name);
        REQUIRE(in);
        const cnf f = read_dimacs(in, name);
        for (auto policy : {restart_policy::glucose, restart_policy::luby}) {
            config c;
            c.restarts = policy;
            solver<> s(c);
            load(s, f);
            const result r = s.solve();
            INFO(name);
            REQUIRE(r == (answer == "SAT" ? result::sat : result::unsat));
            if (r == result::sat) REQUIRE(satisfies(f.clauses, s.model()));
        }
        ++files;
    }
    CHECK(files >= 20);
}

TEST_CASE("random small formulas agree with an exhaustive check", "[sat][search]") {
    std::mt19937_64 rng(2024);
    int sat = 0, unsat = 0;
    for (int round = 0; round < 2500; ++round) {
        const int n = 1 + static_cast<int>(rng() % 12);
        const int m = static_cast<int>(rng() % (5 * n + 1));
        const clause_list f = random_formula(rng, n, m, 1, 4);
        config c;
        c.restarts = round % 2 ? restart_policy::luby : restart_policy::glucose;
        c.luby_unit = 2;
        c.reduce_first = 3;
        c.reduce_increment = 1;
        c.phase_saving = round % 3 != 0;
        c.default_phase = round % 5 == 0;
        c.seed = static_cast<std::uint64_t>(round % 4);
        solver<> s(c);
        load(s, f, n);
        const result r = s.solve();
        const bool expected = brute_force_sat(f, n);
        INFO("round " << round);
        REQUIRE(r == (expected ? result::sat : result::unsat));
        if (r == result::sat) {
            REQUIRE(s.model().size() == static_cast<std::size_t>(n));
            REQUIRE(satisfies(f, s.model()));
            ++sat;
        } else {
            REQUIRE_FALSE(s.okay());
            ++unsat;
        }
    }
    CHECK(sat > 300);
    CHECK(unsat > 300);
}

TEST_CASE("clauses added between solves", "[sat][search]") {
    std::mt19937_64 rng(99);
    for (int round = 0; round < 300; ++round) {
        const int n = 10;
        clause_list all;
        solver<> s;
        s.reserve_vars(n);
        for (int step = 0; step < 8; ++step) {
            const clause_list more = random_formula(rng, n, 6, 1, 3);
            for (const auto& c : more) {
                all.push_back(c);
                s.add_clause(std::span<const lit>(c));
            }
            const result r = s.solve();
            REQUIRE(r == (brute_force_sat(all, n) ? result::sat : result::unsat));
            if (r == result::sat) REQUIRE(satisfies(all, s.model()));
            if (r == result::unsat) {
                REQUIRE_FALSE(s.add_clause({L(1), L(2)}));
                break;
            }
        }
    }
}

TEST_CASE("a fresh solver of a grown formula takes the old one's learnt clauses up to an lbd", "[sat][search]") {
    std::mt19937_64 rng(20261220);
    std::size_t adopted = 0;
    int unsat = 0;
    for (int round = 0; round < 200; ++round) {
        const int n = 12 + static_cast<int>(rng() % 3);
        const clause_list f = random_formula(rng, n, 4 * n, 3, 3);
        clause_list grown = f;
        for (const auto& c : random_formula(rng, n, static_cast<int>(rng() % 6), 1, 3)) grown.push_back(c);
        solver<> old;
        load(old, f, n);
        (void)old.solve();
        const unsigned max_lbd = 1 + static_cast<unsigned>(round % 6);
        std::size_t kept = 0;
        for (clause_ref c : internals::learnts(old)) kept += internals::arena(old).lbd(c) <= max_lbd;
        solver<> fresh;
        load(fresh, grown, n);
        const std::size_t before = internals::learnts(fresh).size();
        fresh.adopt_learnts(old, max_lbd);
        INFO("round " << round);
        // Each one it keeps is one of old's clauses, so every model of f satisfies it.
        const auto& arena = internals::arena(fresh);
        REQUIRE(internals::learnts(fresh).size() - before <= kept);
        for (std::size_t k = before; k < internals::learnts(fresh).size(); ++k) {
            const clause_ref c = internals::learnts(fresh)[k];
            REQUIRE(arena.lbd(c) <= max_lbd);
            std::vector<lit> clause;
            for (std::uint32_t i = 0; i < arena.size(c); ++i) clause.push_back(arena.literal(c, i));
            for (std::uint32_t a = 0; a < (1u << n); ++a)
                if (satisfies(f, a)) REQUIRE(satisfies(clause_list{clause}, a));
            ++adopted;
        }
        const result r = fresh.solve();
        REQUIRE(r == (brute_force_sat(grown, n) ? result::sat : result::unsat));
        if (r == result::sat) REQUIRE(satisfies(grown, fresh.model()));
        unsat += r == result::unsat;
    }
    CHECK(adopted > 20);
    CHECK(unsat > 20);
    CHECK(unsat < 180);
}

TEST_CASE("add_clause accepts duplicates, tautologies, and literals fixed at level 0", "[sat][search]") {
    solver<> s;
    CHECK(s.add_clause({L(1), L(1), L(-2), L(1)}));
    CHECK(s.add_clause({L(3), L(-3)})); // tautology: nothing added
    CHECK(s.num_clauses() == 1);
    CHECK(s.add_clause({L(2)}));
    CHECK(s.add_clause({L(-1), L(-2), L(4)})); // ¬2 is false at level 0: becomes ¬1 ∨ 4
    CHECK(s.solve() == result::sat);
    CHECK(s.model_value(L(1)) == lbool::true_);
    CHECK(s.model_value(L(4)) == lbool::true_);
    CHECK(s.add_clause({}) == false);
    CHECK(s.solve() == result::unsat);
}

TEST_CASE("raise_activity puts a variable first in the decision order", "[sat][search]") {
    // x2 -> x0, x2 -> x1, each decided true: x2 first implies the others, x0 first
    // (then x1) leaves x2 to decide.
    for (bool x2_first : {false, true}) {
        CAPTURE(x2_first);
        hybrid::sat::solver<void> s({.default_phase = true});
        s.reserve_vars(3);
        s.add_clause({lit::negative(2), lit::positive(0)});
        s.add_clause({lit::negative(2), lit::positive(1)});
        if (x2_first) {
            s.raise_activity(2, 3e-3);
        } else {
            s.raise_activity(0, 3e-3);
            s.raise_activity(1, 2e-3);
            s.raise_activity(2, 1e-3);
        }
        s.raise_activity(2, 0); // never lowers
        REQUIRE(s.solve() == result::sat);
        CHECK(s.stats().decisions == (x2_first ? 1u : 3u));
    }
}

TEST_CASE("limits stop the search with unknown, and the solver stays usable", "[sat][search]") {
    std::mt19937_64 rng(8);
    const clause_list f = random_formula(rng, 150, 640, 3, 3);
    {
        config c;
        c.conflict_limit = 10;
        solver<> s(c);
        load(s, f, 150);
        CHECK(s.solve() == result::unknown);
        CHECK(s.stats().conflicts == 10);
        s.settings().conflict_limit = -1;
        const result r = s.solve();
        CHECK(r != result::unknown);
        if (r == result::sat) CHECK(satisfies(f, s.model()));
    }
    {
        std::atomic<bool> stop{true};
        config c;
        c.interrupt = &stop;
        solver<> s(c);
        load(s, f, 150);
        CHECK(s.solve() == result::unknown);
    }
    {
        config c;
        c.time_limit = 1e-9;
        solver<> s(c);
        load(s, f, 150);
        CHECK(s.solve() == result::unknown);
    }
}

} // namespace search_test
