// The propagator hook (sat/propagator.hpp, sat/integrate.hpp): a lazy "at most k of these
// variables are true" theory gives the same answers and projected model counts as its
// explicit encoding; the callbacks keep their contract; a hook with no callbacks costs
// nothing (same search, step for step).
#include <catch2/catch.hpp>

#include <stdexcept>

#include "sat/internals.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace propagator_test {
using namespace sat_test;

namespace {

/// At most k of `vars` are true, explained lazily: in propagate (conflicts and
/// propagations, as learnt or permanent clauses, sometimes skipped) and in check_model.
struct at_most_k {
    std::vector<var> vars;
    int k = 1;
    std::mt19937_64 rng{1};
    std::vector<std::pair<var, int>> assigned; // observed assignments (variable, level), trail order
    std::uint64_t explanations = 0, refusals = 0;

    using S = solver<at_most_k>;
    clause_kind kind() { return rng() % 2 ? clause_kind::learnt : clause_kind::permanent; }

    void notify_assignment(S& s, lit l) { assigned.push_back({l.variable(), s.level(l.variable())}); }
    void notify_backtrack(S&, int level) {
        while (!assigned.empty() && assigned.back().second > level) assigned.pop_back();
    }
    std::vector<var> true_vars(const S& s) const {
        std::vector<var> t;
        for (auto [v, level] : assigned) {
            REQUIRE(s.value(v) != lbool::undef);
            REQUIRE(s.level(v) == level);
            if (s.value(v) == lbool::true_) t.push_back(v);
        }
        return t;
    }
    void propagate(S& s) {
        if (rng() % 2 == 0) return; // lazy: leave it to check_model or a later fixpoint
        std::vector<var> t = true_vars(s);
        if (static_cast<int>(t.size()) > k) {
            std::shuffle(t.begin(), t.end(), rng);
            std::vector<lit> c;
            for (int i = 0; i <= k; ++i) c.push_back(lit::negative(t[i]));
            s.add_clause_during_search(c, kind());
            ++explanations;
        } else if (static_cast<int>(t.size()) == k) {
            for (var u : vars) {
                if (s.value(u) != lbool::undef || rng() % 3 == 0) continue;
                std::vector<lit> c;
                for (var v : t) c.push_back(lit::negative(v));
                c.push_back(lit::negative(u));
                s.add_clause_during_search(c, kind());
                ++explanations;
            }
        }
    }
    bool check_model(S& s) {
        std::vector<var> t;
        for (var v : vars) {
            REQUIRE(s.value(v) != lbool::undef);
            if (s.value(v) == lbool::true_) t.push_back(v);
        }
        if (static_cast<int>(t.size()) <= k) return true;
        std::vector<lit> c;
        for (int i = 0; i <= k; ++i) c.push_back(lit::negative(t[static_cast<std::size_t>(i)]));
        s.add_clause_during_search(c, kind());
        ++refusals;
        return false;
    }
};

void add_explicit_at_most_k(clause_list& f, const std::vector<var>& vars, int k) {
    // Every (k+1)-subset has a false literal.
    const int n = static_cast<int>(vars.size());
    for (std::uint32_t subset = 0; subset < (1u << n); ++subset) {
        if (std::popcount(subset) != k + 1) continue;
        std::vector<lit> c;
        for (int i = 0; i < n; ++i)
            if (subset >> i & 1) c.push_back(lit::negative(vars[static_cast<std::size_t>(i)]));
        f.push_back(c);
    }
}

} // namespace

TEST_CASE("a lazy at-most-k theory equals its explicit encoding", "[sat][propagator]") {
    std::mt19937_64 rng(123);
    std::uint64_t explanations = 0, refusals = 0;
    for (int round = 0; round < 1500; ++round) {
        const int n = 4 + static_cast<int>(rng() % 7);
        const clause_list f = random_formula(rng, n, static_cast<int>(rng() % (2 * n)), 1, 3);
        at_most_k theory;
        theory.rng.seed(round);
        theory.k = static_cast<int>(rng() % 3);
        for (var v = 0; v < n; ++v)
            if (rng() % 3 != 0 && theory.vars.size() < 7) theory.vars.push_back(v);
        clause_list encoded = f;
        add_explicit_at_most_k(encoded, theory.vars, theory.k);

        solver<at_most_k> lazy(theory);
        load(lazy, f, n);
        for (var v : theory.vars) lazy.observe(v);
        solver<> eager;
        load(eager, encoded, n);
        INFO("round " << round);
        const result r = lazy.solve();
        REQUIRE(r == eager.solve());
        REQUIRE(r == (brute_force_sat(encoded, n) ? result::sat : result::unsat));
        if (r == result::sat) REQUIRE(satisfies(encoded, lazy.model()));

        std::vector<var> projection;
        std::uint32_t mask = 0;
        for (var v = 0; v < n; ++v)
            if (rng() % 2) {
                projection.push_back(v);
                mask |= 1u << v;
            }
        if (projection.empty()) mask = (1u << n) - 1;
        const std::uint64_t expected = brute_force_count(encoded, n, mask);
        at_most_k counting_theory; // a fresh theory state for a fresh solver
        counting_theory.vars = theory.vars;
        counting_theory.k = theory.k;
        counting_theory.rng.seed(round + 1);
        solver<at_most_k> lazy_count(counting_theory);
        load(lazy_count, f, n);
        for (var v : theory.vars) lazy_count.observe(v);
        INFO("k " << theory.k << " over " << theory.vars.size() << " of " << n);
        REQUIRE(lazy_count.count_models(projection) == expected);
        solver<> eager_count;
        load(eager_count, encoded, n);
        REQUIRE(eager_count.count_models(projection) == expected);
        explanations += theory.explanations + counting_theory.explanations;
        refusals += theory.refusals + counting_theory.refusals;
    }
    CHECK(explanations > 1000);
    CHECK(refusals > 10);
}

namespace {
/// Checks the contract of the notifications at every call.
struct contract_checker {
    using S = solver<contract_checker>;
    int level = 0;
    std::vector<int> assigned_level; // per observed variable, -1 when unassigned
    std::uint64_t assignments = 0, levels = 0, backtracks = 0, propagations = 0, checks = 0;

    void notify_new_decision_level(S& s) {
        REQUIRE(s.decision_level() == level + 1);
        level = s.decision_level();
        ++levels;
    }
    void notify_assignment(S& s, lit l) {
        const var v = l.variable();
        REQUIRE(s.value(l) == lbool::true_);
        REQUIRE(assigned_level[static_cast<std::size_t>(v)] == -1); // once per assignment
        REQUIRE(s.level(v) == s.decision_level());
        REQUIRE(s.decision_level() == level);
        assigned_level[static_cast<std::size_t>(v)] = s.level(v);
        ++assignments;
    }
    void notify_backtrack(S& s, int new_level) {
        REQUIRE(new_level <= level);
        REQUIRE(s.decision_level() == new_level);
        for (std::size_t v = 0; v < assigned_level.size(); ++v) {
            if (assigned_level[v] > new_level) {
                REQUIRE(s.value(static_cast<var>(v)) == lbool::undef);
                assigned_level[v] = -1;
            } else if (assigned_level[v] >= 0) {
                REQUIRE(s.value(static_cast<var>(v)) != lbool::undef);
            }
        }
        level = new_level;
        ++backtracks;
    }
    void propagate(S& s) {
        ++propagations;
        REQUIRE(s.decision_level() == level);
        for (std::size_t v = 0; v < assigned_level.size(); ++v)
            REQUIRE((s.value(static_cast<var>(v)) != lbool::undef) == (assigned_level[v] >= 0));
    }
    bool check_model(S& s) {
        ++checks;
        for (var v = 0; v < s.num_vars(); ++v) REQUIRE(s.value(v) != lbool::undef);
        return true;
    }
};
} // namespace

TEST_CASE("the callbacks keep their contract", "[sat][propagator]") {
    std::mt19937_64 rng(5);
    contract_checker totals;
    for (int round = 0; round < 200; ++round) {
        const int n = 30;
        const clause_list f = random_formula(rng, n, 128, 3, 3);
        contract_checker checker;
        checker.assigned_level.assign(n, -1);
        solver<contract_checker> s(checker);
        load(s, f, n);
        for (var v = 0; v < n; ++v) s.observe(v); // level-0 values are notified here
        std::vector<lit> assumptions{lit::make(0, rng() & 1), lit::make(1, rng() & 1)};
        const result r = s.solve(round % 2 ? std::span<const lit>(assumptions) : std::span<const lit>());
        REQUIRE(r != result::unknown);
        CHECK(checker.level == 0); // the solve ended with a backtrack to 0
        if (r == result::sat) CHECK(checker.checks >= 1);
        totals.levels += checker.levels;
        totals.backtracks += checker.backtracks;
        totals.assignments += checker.assignments;
    }
    CHECK(totals.levels > 0);
    CHECK(totals.backtracks > 200);
    CHECK(totals.assignments > 0);
}

namespace {
struct bad_checker {
    bool check_model(solver<bad_checker>&) { return false; }
};
struct nothing {};
} // namespace

TEST_CASE("refusing a model without a falsified clause is a contract violation", "[sat][propagator]") {
    bad_checker bad;
    solver<bad_checker> s(bad);
    s.add_clause({L(1), L(2)});
    CHECK_THROWS_AS(s.solve(), std::logic_error);
    CHECK(s.decision_level() == 0);
}

TEST_CASE("a propagator with no callbacks runs the very same search as none", "[sat][propagator]") {
    std::mt19937_64 rng(6);
    for (int round = 0; round < 5; ++round) {
        const clause_list f = random_formula(rng, 120, 510, 3, 3);
        nothing empty;
        solver<nothing> hooked(empty);
        solver<> plain;
        load(hooked, f, 120);
        load(plain, f, 120);
        REQUIRE(hooked.solve() == plain.solve());
        CHECK(hooked.stats().decisions == plain.stats().decisions);
        CHECK(hooked.stats().conflicts == plain.stats().conflicts);
        CHECK(hooked.stats().propagations == plain.stats().propagations);
    }
}

} // namespace propagator_test
