// Learnt-clause reduction (sat/reduce.hpp): core clauses and reasons survive, the worse
// half of the local clauses goes, references survive the compaction, and the compaction
// leaves the clauses before the first garbage one in place.
#include <catch2/catch.hpp>

#include "sat/internals.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace reduce_test {
using namespace sat_test;

TEST_CASE("reduce keeps core clauses and reasons, halves the local tier", "[sat][reduce]") {
    solver<> s;
    const int n = 120;
    s.reserve_vars(n);
    std::vector<clause_ref> core, local;
    for (int i = 0; i < 30; ++i) { // on disjoint variables, so that one clause alone can be made a reason
        std::vector<lit> c;
        for (int k = 0; k < 4; ++k) c.push_back(lit::make(static_cast<var>(4 * i + k), k & 1));
        const unsigned lbd = i < 5 ? 2 : 10;
        const clause_ref r = internals::add_learnt(s, c, lbd);
        internals::set_activity(s, r, static_cast<float>(i));
        (i < 5 ? core : local).push_back(r);
    }
    // Make the lowest-activity local clause the reason of an assignment: deciding its other
    // literals false makes it unit, and propagation makes its first literal true through it.
    const clause_ref reason = local.front();
    const lit implied = internals::arena(s).literal(reason, 0);
    std::vector<lit> others; // read before propagation reorders the clause
    for (std::uint32_t k = 1; k < internals::arena(s).size(reason); ++k)
        others.push_back(internals::arena(s).literal(reason, k));
    for (lit other : others) {
        internals::decide(s, ~other);
        REQUIRE(internals::propagate_units(s));
    }
    REQUIRE(s.value(implied) == lbool::true_);
    REQUIRE(internals::reason(s, implied.variable()) == reason);
    const std::size_t before = internals::learnts(s).size();
    internals::reduce(s);
    const auto& after = internals::learnts(s);
    CHECK(after.size() == before - local.size() / 2 + 1); // the locked one is spared
    CHECK(s.stats().removed_clauses == local.size() / 2 - 1);
    // The reason was forwarded by the compaction and still names the implied literal.
    const std::uint32_t forwarded = internals::reason(s, implied.variable());
    REQUIRE_FALSE(is_binary_reason(forwarded));
    CHECK(internals::arena(s).literal(forwarded, 0) == implied);
    unsigned core_left = 0;
    for (clause_ref c : after) core_left += internals::arena(s).lbd(c) <= 2;
    CHECK(core_left == core.size());
}

TEST_CASE("compaction moves only the clauses after the first garbage one", "[sat][reduce]") {
    clause_arena arena;
    std::vector<clause_ref> refs;
    for (int i = 0; i < 5; ++i) {
        const std::vector<lit> c{lit::positive(3 * i), lit::positive(3 * i + 1), lit::negative(3 * i + 2)};
        refs.push_back(arena.allocate(c, true, 3));
    }
    CHECK(arena.first_garbage() == arena.total_words());
    arena.mark_garbage(refs[3]);
    arena.mark_garbage(refs[1]);
    CHECK(arena.first_garbage() == refs[1]);
    std::vector<std::pair<clause_ref, clause_ref>> moved;
    arena.compact([&](clause_ref from, clause_ref to) { moved.push_back({from, to}); });
    // refs[0] stays where it was and is not forwarded; refs[2] and refs[4] move down.
    REQUIRE(moved.size() == 2);
    CHECK(moved[0] == std::pair{refs[2], refs[1]});
    CHECK(moved[1] == std::pair{refs[4], refs[1] + (refs[2] - refs[1])});
    CHECK(arena.literal(refs[0], 0) == lit::positive(0));
    CHECK(arena.literal(moved[0].second, 0) == lit::positive(6));
    CHECK(arena.literal(moved[1].second, 0) == lit::positive(12));
    CHECK(arena.wasted_words() == 0);
    CHECK(arena.first_garbage() == arena.total_words());
}

TEST_CASE("frequent reductions keep the search correct", "[sat][reduce]") {
    std::mt19937_64 rng(17);
    for (int round = 0; round < 20; ++round) {
        const int n = 50;
        const clause_list f = random_formula(rng, n, 213, 3, 3);
        config c;
        c.reduce_first = 20;
        c.reduce_increment = 5;
        solver<> a(c), b;
        load(a, f, n);
        load(b, f, n);
        const result ra = a.solve(), rb = b.solve();
        REQUIRE(ra == rb);
        if (ra == result::sat) REQUIRE(satisfies(f, a.model()));
        if (a.stats().conflicts > 100) CHECK(a.stats().reductions > 0);
    }
}

} // namespace reduce_test
