#pragma once
// White-box access to hybrid::sat::solver for the component tests, and the shared helpers
// of tests/sat: random formulas and brute-force answers.
#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include <hybrid/sat.hpp>

namespace hybrid::sat::detail {
struct solver_internals {
    template <class S> static void decide(S& s, lit l) {
        s.new_decision_level();
        s.assign(l, reason_none);
    }
    template <class S> static bool propagate_units(S& s) { return s.propagate_units(); }
    template <class S> static void backtrack(S& s, int level) { s.backtrack(level); }
    template <class S> static int analyze(S& s, unsigned& lbd) { return s.analyze(lbd); }
    template <class S> static std::vector<lit> learnt_clause(const S& s) {
        return {s.learnt_clause_.begin(), s.learnt_clause_.end()};
    }
    template <class S> static std::vector<lit> trail(const S& s) { return {s.trail_.begin(), s.trail_.end()}; }
    template <class S> static std::uint32_t reason(const S& s, var v) { return s.vars_[v].reason; }
    template <class S> static clause_ref add_learnt(S& s, std::vector<lit> c, unsigned lbd) {
        return s.attach(c, true, lbd);
    }
    template <class S> static void assign(S& s, lit l, std::uint32_t reason) { s.assign(l, reason); }
    template <class S> static void reduce(S& s) { s.reduce(); }
    template <class S> static const std::vector<clause_ref>& learnts(const S& s) { return s.learnts_; }
    template <class S> static const clause_arena& arena(const S& s) { return s.arena_; }
    template <class S> static void set_activity(S& s, clause_ref c, float a) { s.arena_.set_activity(c, a); }
};
} // namespace hybrid::sat::detail

namespace sat_test {
using namespace hybrid::sat;
using internals = hybrid::sat::detail::solver_internals;
using clause_list = std::vector<std::vector<lit>>;

inline lit L(int dimacs) { return lit::from_dimacs(dimacs); }

/// A random CNF over n variables: m clauses of 1..max_len literals.
inline clause_list random_formula(std::mt19937_64& rng, int n, int m, int min_len = 1, int max_len = 4) {
    clause_list f;
    std::uniform_int_distribution<int> var_d(0, n - 1), len_d(min_len, max_len), sign_d(0, 1);
    for (int i = 0; i < m; ++i) {
        std::vector<lit> c;
        const int len = len_d(rng);
        for (int k = 0; k < len; ++k) c.push_back(lit::make(var_d(rng), sign_d(rng)));
        f.push_back(c);
    }
    return f;
}

inline bool satisfies(const clause_list& f, std::uint32_t assignment) {
    for (const auto& c : f) {
        bool sat = false;
        for (lit l : c) sat = sat || (((assignment >> l.variable()) & 1u) != l.negated());
        if (!sat) return false;
    }
    return true;
}

inline bool satisfies(const clause_list& f, const std::vector<lbool>& model) {
    for (const auto& c : f) {
        bool sat = false;
        for (lit l : c) {
            const lbool v = model[l.variable()];
            sat = sat || (v == (l.negated() ? lbool::false_ : lbool::true_));
        }
        if (!sat) return false;
    }
    return true;
}

/// Number of assignments of the n variables satisfying f and `extra`, projected on the
/// variables of mask (distinct restrictions counted once).
inline std::uint64_t brute_force_count(const clause_list& f, int n, std::uint32_t mask) {
    std::vector<bool> seen(std::size_t{1} << n, false);
    std::uint64_t count = 0;
    for (std::uint32_t a = 0; a < (1u << n); ++a)
        if (satisfies(f, a) && !seen[a & mask]) {
            seen[a & mask] = true;
            ++count;
        }
    return count;
}

inline bool brute_force_sat(const clause_list& f, int n) {
    for (std::uint32_t a = 0; a < (1u << n); ++a)
        if (satisfies(f, a)) return true;
    return false;
}

template <class S> void load(S& s, const clause_list& f, int n) {
    s.reserve_vars(n);
    for (const auto& c : f) s.add_clause(std::span<const lit>(c));
}
} // namespace sat_test
