// Unit propagation (sat/propagate.hpp): two watched literals with blockers and inline
// binary clauses reach the same fixpoint, and find the same conflicts, as a naive
// propagation to fixpoint over all clauses.
#include <catch2/catch.hpp>

#include "sat/internals.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace propagate_test {
using namespace sat_test;

namespace {
// Naive unit propagation: values per variable (0 false, 1 true, 2 unassigned); false on conflict.
bool naive_propagate(const clause_list& f, std::vector<int>& values) {
    for (bool changed = true; changed;) {
        changed = false;
        for (const auto& c : f) {
            int unassigned = 0;
            lit last{};
            bool sat = false;
            for (lit l : c) {
                const int v = values[l.variable()];
                if (v == 2) {
                    ++unassigned;
                    last = l;
                } else if (v == (l.negated() ? 0 : 1)) {
                    sat = true;
                }
            }
            if (sat) continue;
            if (unassigned == 0) return false;
            if (unassigned == 1) {
                values[last.variable()] = last.negated() ? 0 : 1;
                changed = true;
            }
        }
    }
    return true;
}
} // namespace

TEST_CASE("a chain of implications propagates through binary and long clauses", "[sat][propagate]") {
    solver<> s;
    s.reserve_vars(5);
    s.add_clause({L(-1), L(2)});        // 1 → 2
    s.add_clause({L(-2), L(-3), L(4)}); // 2 ∧ 3 → 4
    s.add_clause({L(-4), L(5)});        // 4 → 5
    internals::decide(s, L(3));
    REQUIRE(internals::propagate_units(s));
    CHECK(s.value(L(4)) == lbool::undef);
    internals::decide(s, L(1));
    REQUIRE(internals::propagate_units(s));
    CHECK(s.value(L(2)) == lbool::true_);
    CHECK(s.value(L(4)) == lbool::true_);
    CHECK(s.value(L(5)) == lbool::true_);
    CHECK(s.level(3) == 2);
    internals::backtrack(s, 1);
    CHECK(s.value(L(5)) == lbool::undef);
    CHECK(s.value(L(3)) == lbool::true_);
}

TEST_CASE("a falsified clause is reported as a conflict", "[sat][propagate]") {
    solver<> s;
    s.reserve_vars(3);
    s.add_clause({L(-1), L(2)});
    s.add_clause({L(-1), L(3)});
    s.add_clause({L(-2), L(-3)});
    internals::decide(s, L(1));
    CHECK_FALSE(internals::propagate_units(s));
}

TEST_CASE("level-0 units from add_clause propagate at once", "[sat][propagate]") {
    solver<> s;
    CHECK(s.add_clause({L(1), L(2)}));
    CHECK(s.add_clause({L(-1)}));
    CHECK(s.value(L(2)) == lbool::true_);
    CHECK(s.level(1) == 0);
    CHECK_FALSE(s.add_clause({L(-2)}));
    CHECK_FALSE(s.okay());
}

TEST_CASE("watched propagation agrees with naive propagation", "[sat][propagate]") {
    std::mt19937_64 rng(7);
    for (int round = 0; round < 400; ++round) {
        const int n = 12;
        clause_list f = random_formula(rng, n, 30, 2, 5);
        for (auto& c : f) { // the naive propagation counts a repeated literal twice
            std::sort(c.begin(), c.end());
            c.erase(std::unique(c.begin(), c.end()), c.end());
        }
        solver<> s;
        load(s, f, n);
        if (!s.okay()) continue;
        std::vector<int> values(n, 2);
        for (var v = 0; v < n; ++v)
            if (s.value(v) != lbool::undef) values[v] = s.value(v) == lbool::true_;
        REQUIRE(naive_propagate(f, values));
        // Decide random unassigned literals until a conflict or a full assignment.
        for (;;) {
            std::vector<var> free;
            for (var v = 0; v < n; ++v)
                if (values[v] == 2) free.push_back(v);
            if (free.empty()) break;
            const var v = free[rng() % free.size()];
            const lit d = lit::make(v, rng() & 1);
            internals::decide(s, d);
            values[v] = d.negated() ? 0 : 1;
            const bool naive_ok = naive_propagate(f, values);
            const bool ok = internals::propagate_units(s);
            REQUIRE(ok == naive_ok);
            if (!ok) break;
            for (var u = 0; u < n; ++u) REQUIRE(static_cast<int>(s.value(u)) == values[u]);
            // Sometimes jump back a few levels and compare again.
            if (s.decision_level() > 2 && rng() % 3 == 0) {
                const int level = static_cast<int>(rng() % static_cast<unsigned>(s.decision_level()));
                internals::backtrack(s, level);
                for (var u = 0; u < n; ++u) values[u] = s.value(u) == lbool::undef ? 2 : static_cast<int>(s.value(u));
                REQUIRE(naive_propagate(f, values));
                for (var u = 0; u < n; ++u) REQUIRE(static_cast<int>(s.value(u)) == values[u]);
            }
        }
    }
}

} // namespace propagate_test
