// The SAT solver, differentially, as a planner uses it: one solver per formula, several
// solves with random assumptions, clauses added between the solves. Every answer is
// checked against an exhaustive check of the same formula and assumptions, every model
// against the clauses, every failed-assumption set for being a real core; and the last
// formula of each round against MiniSat (skipped with a warning when it is absent).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>
#include <random>
#include <string>

#include <unistd.h>

#include "sat/internals.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace solver_differential_test {
using namespace sat_test;

namespace {

/// Whether some assignment satisfies every clause and sets every literal of `fixed`.
bool exhaustive_sat(const clause_list& f, int n, const std::vector<lit>& fixed) {
    for (std::uint32_t a = 0; a < (1u << n); ++a) {
        bool ok = satisfies(f, a);
        for (lit l : fixed) ok = ok && (((a >> l.variable()) & 1u) != 0) != l.negated();
        if (ok) return true;
    }
    return false;
}

/// MiniSat's answer on the clauses with the assumptions as units: 10 sat, 20 unsat,
/// -1 when minisat is not installed.
int minisat_answer(const clause_list& f, int n, const std::vector<lit>& assumptions) {
    static const bool installed = std::system("command -v minisat > /dev/null 2>&1") == 0;
    if (!installed) return -1;
    const std::string path = "/tmp/hybrid-reliability-" + std::to_string(::getpid()) + ".cnf";
    {
        std::ofstream out(path);
        clause_list all = f;
        for (lit l : assumptions) all.push_back({l});
        write_dimacs(out, n, all);
    }
    const int status = std::system(("minisat -verb=0 " + path + " > /dev/null 2>&1").c_str());
    std::remove(path.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -2;
}

std::vector<lit> random_assumptions(std::mt19937_64& rng, int n) {
    std::vector<lit> a;
    const int k = static_cast<int>(rng() % 4);
    for (int i = 0; i < k; ++i) a.push_back(lit::make(static_cast<var>(rng() % n), rng() % 2));
    return a;
}

} // namespace

TEST_CASE("incremental solves under assumptions agree with an exhaustive check and MiniSat", "[reliability][sat]") {
    std::mt19937_64 rng(20240613);
    int sat = 0, unsat = 0, cores = 0, minisat_checked = 0;
    bool minisat_missing = false;
    for (int round = 0; round < 400; ++round) {
        const int n = 3 + static_cast<int>(rng() % 10);
        config c;
        c.restarts = round % 2 ? restart_policy::luby : restart_policy::glucose;
        c.luby_unit = 2;
        c.reduce_first = 4;
        c.reduce_increment = 1;
        c.seed = static_cast<std::uint64_t>(round % 3);
        solver<> s(c);
        s.reserve_vars(n);
        clause_list f;
        std::vector<lit> assumptions;
        const int solves = 2 + static_cast<int>(rng() % 5);
        for (int k = 0; k < solves; ++k) {
            // More clauses each time: the formula only grows, as the planner's does.
            for (const auto& clause : random_formula(rng, n, static_cast<int>(rng() % (2 * n + 1)), 1, 4)) {
                f.push_back(clause);
                s.add_clause(clause);
            }
            assumptions = random_assumptions(rng, n);
            const result r = s.solve(assumptions);
            INFO("round " << round << ", solve " << k << ", " << n << " variables, " << f.size() << " clauses");
            REQUIRE(r == (exhaustive_sat(f, n, assumptions) ? result::sat : result::unsat));
            if (r == result::sat) {
                REQUIRE(satisfies(f, s.model()));
                for (lit l : assumptions) REQUIRE(s.model_value(l) == lbool::true_);
                ++sat;
            } else {
                // The failed assumptions are assumptions, and they alone make the formula unsat.
                for (lit l : s.failed_assumptions())
                    REQUIRE(std::find(assumptions.begin(), assumptions.end(), l) != assumptions.end());
                REQUIRE_FALSE(exhaustive_sat(f, n, s.failed_assumptions()));
                cores += !s.failed_assumptions().empty();
                ++unsat;
            }
            if (!s.okay()) break; // unsat without assumptions stays unsat
        }
        if (round % 4 == 0) {
            const int expected = exhaustive_sat(f, n, assumptions) ? 10 : 20;
            const int answer = minisat_answer(f, n, assumptions);
            if (answer == -1) {
                minisat_missing = true;
            } else {
                INFO("round " << round);
                REQUIRE(answer == expected);
                ++minisat_checked;
            }
        }
    }
    if (minisat_missing)
        WARN("minisat is not installed: the answers were not cross-checked with it");
    else
        CHECK(minisat_checked == 100);
    CHECK(sat > 200);
    CHECK(unsat > 200);
    CHECK(cores > 20);
}

} // namespace solver_differential_test
