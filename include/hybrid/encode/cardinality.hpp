#pragma once
// Compact cardinality encodings whose auxiliary variables are functionally
// determined by the inputs, so model counts stay plan counts.
//
// The ladder (a sequential counter with one register, Sinz 2005, written as a
// full definition): s_i <-> x_0 ∨ … ∨ x_i. At-most-one adds s_{i-1} -> ¬x_i;
// at-least-one is the unit s_{k-1}. 3k clauses and k auxiliaries instead of
// k²/2 binary clauses; s_{k-1} doubles as the "some member is true" literal.
#include <initializer_list>
#include <span>
#include <vector>

#include "sink.hpp"

namespace hybrid::encode {

template <clause_sink S> void clause(S& s, std::initializer_list<sat::lit> c) {
    s.add_clause(std::span<const sat::lit>(c.begin(), c.size()));
}

/// Defines and returns the "some x is true" literal; with `at_most_one`, also
/// forbids two true. An empty list yields a literal fixed to false.
template <clause_sink S> sat::lit ladder(S& s, std::span<const sat::lit> x, bool at_most_one) {
    if (x.empty()) {
        sat::lit f = sat::lit::positive(s.new_var());
        clause(s, {~f});
        return f;
    }
    if (x.size() == 1) return x[0];
    sat::lit prev = x[0];
    for (std::size_t i = 1; i < x.size(); ++i) {
        sat::lit cur = sat::lit::positive(s.new_var());
        clause(s, {~x[i], cur});       // x_i -> s_i
        clause(s, {~prev, cur});       // s_{i-1} -> s_i
        clause(s, {~cur, prev, x[i]}); // s_i -> s_{i-1} ∨ x_i
        if (at_most_one) clause(s, {~prev, ~x[i]});
        prev = cur;
    }
    return prev;
}

/// The literal of a ∧ b ∧ … defined exactly (f <-> conjunction); `scratch`
/// is reused for the long clause so that a hot encoding loop does not allocate.
template <clause_sink S> sat::lit conjunction(S& s, std::span<const sat::lit> x, std::vector<sat::lit>& scratch) {
    if (x.size() == 1) return x[0];
    sat::lit f = sat::lit::positive(s.new_var());
    scratch.assign(1, f);
    for (sat::lit l : x) {
        clause(s, {~f, l});
        scratch.push_back(~l);
    }
    s.add_clause(scratch);
    return f;
}
template <clause_sink S> sat::lit conjunction(S& s, std::span<const sat::lit> x) {
    std::vector<sat::lit> scratch;
    return conjunction(s, x, scratch);
}

} // namespace hybrid::encode
