#pragma once
// Projected model enumeration by blocking clauses: after each model, the clause "differ
// from this model on the projection" is added permanently and the search is resumed, so
// that the learnt clauses of one solve serve the next (the simplest scheme of Gebser,
// Kaufmann & Schaub, "Solution enumeration for projected Boolean search problems", 2009).
#include <type_traits>

#include "solver.hpp"

namespace hybrid::sat {

template <class P>
template <class OnModel>
std::uint64_t solver<P>::enumerate(std::span<const var> projection, std::uint64_t limit, OnModel&& on_model,
                                   std::span<const lit> assumptions) {
    static_assert(std::is_invocable_r_v<bool, OnModel&, const solver&>,
                  "hybrid::sat::solver::enumerate: on_model must be callable as bool(const solver&)");
    std::vector<var> variables(projection.begin(), projection.end());
    if (variables.empty())
        for (var v = 0; v < num_vars(); ++v) variables.push_back(v);
    std::vector<lit> block;
    std::uint64_t found = 0;
    while (limit == 0 || found < limit) {
        if (solve(assumptions) != result::sat) break;
        ++found;
        const bool more = on_model(static_cast<const solver&>(*this));
        block.clear();
        for (var v : variables) block.push_back(lit::make(v, model_value(v) == lbool::true_));
        if (!add_clause(block) || !more) break;
    }
    return found;
}

template <class P> std::uint64_t solver<P>::count_models(std::span<const var> projection, std::uint64_t limit) {
    return enumerate(projection, limit, [](const solver&) { return true; });
}

} // namespace hybrid::sat
