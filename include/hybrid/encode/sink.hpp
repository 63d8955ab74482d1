#pragma once
// Where clauses go: a SAT solver, or a buffer that is written out as DIMACS.
// Anything with new_var() and add_clause(span<const lit>) is a sink.
#include <concepts>
#include <span>
#include <vector>

#include "../sat/types.hpp"

namespace hybrid::encode {

template <class S> concept clause_sink = requires(S& s, std::span<const sat::lit> c) {
    { s.new_var() } -> std::convertible_to<sat::var>;
    s.add_clause(c);
};

/// A sink that keeps the clauses (for --dimacs export and for tests), flat:
/// one literal array and the end offset of each clause.
struct clause_buffer {
    sat::var num_vars = 0;
    std::vector<sat::lit> literals;
    std::vector<std::size_t> ends;

    sat::var new_var() { return num_vars++; }
    void add_clause(std::span<const sat::lit> c) {
        literals.insert(literals.end(), c.begin(), c.end());
        ends.push_back(literals.size());
    }
    std::size_t size() const { return ends.size(); }
    std::span<const sat::lit> clause(std::size_t i) const {
        std::size_t begin = i ? ends[i - 1] : 0;
        return {literals.data() + begin, ends[i] - begin};
    }
    std::vector<std::vector<sat::lit>> clauses() const {
        std::vector<std::vector<sat::lit>> out;
        out.reserve(size());
        for (std::size_t i = 0; i < size(); ++i) out.emplace_back(clause(i).begin(), clause(i).end());
        return out;
    }
};

} // namespace hybrid::encode
