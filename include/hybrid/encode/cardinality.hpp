#pragma once
// Compact cardinality encodings whose auxiliary variables are functionally
// determined by the inputs, so model counts stay plan counts.
//
// The ladder (a sequential counter with one register, Sinz 2005, written as a
// full definition): s_i <-> x_0 ∨ … ∨ x_i. At-most-one adds s_{i-1} -> ¬x_i;
// at-least-one is the unit s_{k-1}. 3k clauses and k auxiliaries instead of
// k²/2 binary clauses; s_{k-1} doubles as the "some member is true" literal.
#include <initializer_list>
#include <optional>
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

/// Rows of "at least j of x_0..x_i", grown on demand (used to block plans that
/// add actions to a step). Row 1 is the ladder without at-most-one.
class at_least_counter {
public:
    explicit at_least_counter(std::vector<sat::lit> x) : x_(std::move(x)) {}

    /// "at least k of x are true" (k >= 1); false literal when k > size.
    template <clause_sink S> sat::lit at_least(S& s, std::size_t k) {
        if (k > x_.size()) {
            if (!false_) {
                false_ = sat::lit::positive(s.new_var());
                clause(s, {~*false_});
            }
            return *false_;
        }
        while (rows_.size() < k) add_row(s);
        return rows_[k - 1].back();
    }

    /// The same literal, if it exists already (no clause to add).
    std::optional<sat::lit> at_least_if_ready(std::size_t k) const {
        if (k > x_.size()) return false_;
        if (rows_.size() < k) return std::nullopt;
        return rows_[k - 1].back();
    }

private:
    template <clause_sink S> void add_row(S& s) {
        std::size_t j = rows_.size() + 1; // this row counts "at least j"
        std::vector<sat::lit> row(x_.size(), sat::no_lit);
        for (std::size_t i = j - 1; i < x_.size(); ++i) {
            if (j == 1 && i == 0) {
                row[i] = x_[0];
                continue;
            }
            sat::lit r = sat::lit::positive(s.new_var());
            bool has_prev = i > j - 1; // R[j][i-1] exists (else it is false)
            sat::lit a = has_prev ? row[i - 1] : sat::no_lit;
            if (j == 1) { // R <-> A ∨ x
                clause(s, {~x_[i], r});
                clause(s, {~a, r});
                clause(s, {~r, a, x_[i]});
            } else {
                sat::lit b = rows_[j - 2][i - 1];
                clause(s, {~b, ~x_[i], r}); // B ∧ x -> R
                if (has_prev) {
                    clause(s, {~a, r});        // A -> R
                    clause(s, {~r, a, b});     // R -> A ∨ B
                    clause(s, {~r, a, x_[i]}); // R -> A ∨ x
                } else {
                    clause(s, {~r, b});
                    clause(s, {~r, x_[i]});
                }
            }
            row[i] = r;
        }
        rows_.push_back(std::move(row));
    }

    std::vector<sat::lit> x_;
    std::vector<std::vector<sat::lit>> rows_;
    std::optional<sat::lit> false_;
};

} // namespace hybrid::encode
