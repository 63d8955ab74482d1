// Conflict analysis (sat/analyze.hpp): the first UIP on a hand-made implication graph,
// recursive minimisation, and the LBD of the learnt clause.
#include <catch2/catch.hpp>

#include "sat/internals.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace analyze_test {
using namespace sat_test;

TEST_CASE("first UIP: the learnt clause cuts at the dominator closest to the conflict", "[sat][analyze]") {
    // Level 1: e. Level 2: a → b, a → c, b ∧ c → d, d ∧ e → g, and ¬d ∨ ¬g conflicts.
    // a is the decision but d dominates the conflict: the clause is ¬d ∨ ¬e.
    enum { a = 1, b, c, d, e, g };
    solver<> s;
    s.reserve_vars(6);
    s.add_clause({L(-a), L(b)});
    s.add_clause({L(-a), L(c)});
    s.add_clause({L(-b), L(-c), L(d)});
    s.add_clause({L(-d), L(-e), L(g)});
    s.add_clause({L(-d), L(-g)});
    internals::decide(s, L(e));
    REQUIRE(internals::propagate_units(s));
    internals::decide(s, L(a));
    REQUIRE_FALSE(internals::propagate_units(s));
    unsigned lbd = 0;
    const int level = internals::analyze(s, lbd);
    const auto& learnt = internals::learnt_clause(s);
    REQUIRE(learnt.size() == 2);
    CHECK(learnt[0] == L(-d)); // asserting literal first
    CHECK(learnt[1] == L(-e)); // then the literal of the backjump level
    CHECK(level == 1);
    CHECK(lbd == 2);
}

TEST_CASE("minimisation removes a literal implied by the others", "[sat][analyze]") {
    // Level 1: x → y. Level 2: a ∧ y → b, and ¬a ∨ ¬x ∨ ¬b conflicts. First UIP gives
    // ¬a ∨ ¬x ∨ ¬y; ¬y is implied by ¬x (reason x → y) and is removed.
    enum { x = 1, y, a, b };
    solver<> s;
    s.reserve_vars(4);
    s.add_clause({L(-x), L(y)});
    s.add_clause({L(-a), L(-y), L(b)});
    s.add_clause({L(-a), L(-x), L(-b)});
    internals::decide(s, L(x));
    REQUIRE(internals::propagate_units(s));
    internals::decide(s, L(a));
    REQUIRE_FALSE(internals::propagate_units(s));
    unsigned lbd = 0;
    const int level = internals::analyze(s, lbd);
    const auto& learnt = internals::learnt_clause(s);
    REQUIRE(learnt.size() == 2);
    CHECK(learnt[0] == L(-a));
    CHECK(learnt[1] == L(-x));
    CHECK(level == 1);
    CHECK(s.stats().minimised_literals == 1);
}

TEST_CASE("a decision literal is never minimised away", "[sat][analyze]") {
    // Level 1: x. Level 2: y. Level 3: a, with a ∧ x ∧ y → b and ¬a ∨ ¬b ∨ ¬x conflicting:
    // the decisions x and y have no reason, so both stay in ¬a ∨ ¬x ∨ ¬y.
    enum { x = 1, y, a, b };
    solver<> s;
    s.reserve_vars(4);
    s.add_clause({L(-a), L(-x), L(-y), L(b)});
    s.add_clause({L(-a), L(-b), L(-x)});
    internals::decide(s, L(x));
    REQUIRE(internals::propagate_units(s));
    internals::decide(s, L(y));
    REQUIRE(internals::propagate_units(s));
    internals::decide(s, L(a));
    REQUIRE_FALSE(internals::propagate_units(s));
    unsigned lbd = 0;
    const int level = internals::analyze(s, lbd);
    auto learnt = internals::learnt_clause(s);
    REQUIRE(learnt.size() == 3);
    CHECK(learnt[0] == L(-a));
    CHECK(learnt[1] == L(-y)); // the highest level below the conflict level
    CHECK(level == 2);
    CHECK(lbd == 3);
}

} // namespace analyze_test
