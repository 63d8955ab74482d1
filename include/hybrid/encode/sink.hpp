#pragma once
// Where clauses go: a SAT solver, or a buffer that is written out as DIMACS.
// Anything with new_var() and add_clause(span<const lit>) is a sink.
#include <concepts>
#include <span>
#include <vector>

#include "../sat/types.hpp"

namespace hybrid::encode {

template <class S>
concept clause_sink = requires(S& s, std::span<const sat::lit> c) {
    { s.new_var() } -> std::convertible_to<sat::var>;
    s.add_clause(c);
};

/// A sink that keeps the clauses (for --dimacs export and for tests).
struct clause_buffer {
    sat::var num_vars = 0;
    std::vector<std::vector<sat::lit>> clauses;
    sat::var new_var() { return num_vars++; }
    void add_clause(std::span<const sat::lit> c) { clauses.emplace_back(c.begin(), c.end()); }
};

} // namespace hybrid::encode
