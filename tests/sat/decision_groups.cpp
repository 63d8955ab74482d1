// Decision groups (sat/decision_groups.hpp): the order of their decisions, the
// invariant under backtracking, and, in the solver, answers and model counts equal to
// brute force with random groups.
#include <catch2/catch.hpp>

#include "sat/internals.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace decision_groups_test {
using namespace sat_test;

namespace {
/// Per literal code: > 0 true, < 0 false, 0 unassigned.
struct assignment {
    explicit assignment(int n) : values(2 * static_cast<std::size_t>(n), 0) {}
    void set(var v, bool value) {
        values[lit::positive(v).code] = value ? 1 : -1;
        values[lit::negative(v).code] = value ? -1 : 1;
    }
    void unset(var v) { values[lit::positive(v).code] = values[lit::negative(v).code] = 0; }
    std::vector<std::int8_t> values;
};
} // namespace

TEST_CASE("a group gives its most active variable, true until one is true, then its saved phase", "[sat][groups]") {
    decision_groups g;
    const std::vector<var> first{0, 1, 2}, second{3, 4};
    g.add(first);
    g.add(second);
    REQUIRE(g.size() == 2);
    assignment a(5);
    const std::vector<double> activity{0.1, 0.5, 0.3, 0.9, 0.2};
    const std::vector<std::uint8_t> phase{1, 1, 0, 1, 1}; // saved phases: all negated but x2
    CHECK(g.pick(a.values.data(), activity.data(), phase.data()) == lit::positive(1)); // the step gets an action
    a.set(1, true);
    CHECK(g.pick(a.values.data(), activity.data(), phase.data()) == lit::positive(2)); // saved phase of x2: true
    a.set(2, false);
    CHECK(g.pick(a.values.data(), activity.data(), phase.data()) == lit::negative(0)); // saved phase: negated
    a.set(0, false);
    CHECK(g.pick(a.values.data(), activity.data(), phase.data()) == lit::positive(3)); // the next group
    a.set(3, true);
    a.set(4, false);
    CHECK(g.pick(a.values.data(), activity.data(), phase.data()) == no_lit);
    CHECK(g.open_holds(a.values.data()));
    // Backtracking unassigns x2: its group gives decisions again.
    a.unset(2);
    g.reopen(2);
    CHECK(g.open_holds(a.values.data()));
    CHECK(g.pick(a.values.data(), activity.data(), phase.data()) == lit::positive(2)); // x1 is true: the saved phase
}

TEST_CASE("dropping fixed variables keeps the groups, their order and a true one", "[sat][groups]") {
    decision_groups g;
    g.add(std::vector<var>{0, 1});
    g.add(std::vector<var>{2});
    g.add(std::vector<var>{3, 4});
    g.drop([](var v) -> std::int8_t { return v == 0 ? 1 : v == 2 ? -1 : 0; }); // x0 true, x2 false for good
    REQUIRE(g.size() == 3);
    assignment a(5);
    const std::vector<double> activity(5, 0.0);
    const std::vector<std::uint8_t> phase(5, 1);
    a.set(0, true); // dropped, but the group remembers it was true: x1 by its saved phase
    CHECK(g.pick(a.values.data(), activity.data(), phase.data()) == lit::negative(1));
    a.set(1, false);
    a.set(2, false);
    CHECK(g.pick(a.values.data(), activity.data(), phase.data()) == lit::positive(3)); // the empty group is skipped
    g.reopen(2); // no longer in a group: nothing to reopen
    CHECK(g.pick(a.values.data(), activity.data(), phase.data()) == lit::positive(3));
}

TEST_CASE("the solver decides the groups first, in their order", "[sat][groups]") {
    // No clause binds x0..x3: every variable is a decision, false by the default phase,
    // but a group's first decision makes one of its variables true.
    solver<> s;
    s.reserve_vars(4);
    s.add_decision_group(std::vector<var>{2, 3});
    s.add_clause({L(1), L(-1), L(2)}); // a tautology: nothing changes
    REQUIRE(s.solve() == result::sat);
    CHECK(s.model_value(var{0}) == lbool::false_);
    CHECK(s.model_value(var{1}) == lbool::false_);
    CHECK((s.model_value(var{2}) == lbool::true_) !=
          (s.model_value(var{3}) == lbool::true_)); // one, then its saved phase
}

TEST_CASE("random groups: the answers, models and counts of brute force", "[sat][groups]") {
    std::mt19937_64 rng(2027);
    for (int round = 0; round < 400; ++round) {
        const int n = 1 + static_cast<int>(rng() % 14);
        const clause_list f = random_formula(rng, n, static_cast<int>(rng() % (4 * n + 1)), 1, 4);
        config c;
        c.seed = 1 + rng() % 5;
        solver<> s(c);
        load(s, f, n);
        // Some variables in groups, in a random order, the rest left to the activity order.
        std::vector<var> vars(static_cast<std::size_t>(n));
        for (var v = 0; v < n; ++v) vars[static_cast<std::size_t>(v)] = v;
        std::shuffle(vars.begin(), vars.end(), rng);
        std::size_t from = 0;
        while (from < vars.size() && rng() % 4 != 0) {
            const std::size_t size = 1 + rng() % 3, to = std::min(vars.size(), from + size);
            s.add_decision_group(std::span<const var>(vars.data() + from, to - from));
            from = to;
        }
        INFO("round " << round << " n " << n);
        const bool sat = brute_force_sat(f, n);
        REQUIRE((s.solve() == result::sat) == sat);
        if (sat) REQUIRE(satisfies(f, s.model()));
        const std::uint64_t count = s.enumerate({}, 0, [&](const solver<>& m) {
            REQUIRE(satisfies(f, m.model()));
            return true;
        });
        REQUIRE(count == brute_force_count(f, n, (1u << n) - 1));
    }
}
} // namespace decision_groups_test
