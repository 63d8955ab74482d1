#pragma once
// Model enumeration: after each model a clause that excludes it is added for good and the
// search is resumed, so that the learnt clauses of one solve serve the next (Gebser,
// Kaufmann & Schaub, "Solution enumeration for projected Boolean search problems", 2009).
// Without a projection the clause is the model's decision nogood: the negations of the
// decisions that imply it, one literal per decision level and no new variable. On a
// projection it is the clause "differ from this model on the projection", since two models
// that agree there may have other decisions.
#include <type_traits>

#include "solver.hpp"

namespace hybrid::sat {

/// Requires: a total assignment (every variable assigned), as inside check_model.
/// Ensures:  out holds ~d for each decision d, deepest first: under the clauses, the
///           decisions imply every other literal, so out is false on this assignment and
///           true on every other model. Assumptions count as decisions.
template <class P> void solver<P>::decision_nogood(std::vector<lit>& out) const {
    assert(trail_.size() == vars_.size());
    out.clear();
    for (int level = decision_level(); level > 0; --level) {
        const std::size_t first = static_cast<std::size_t>(trail_limits_[static_cast<std::size_t>(level - 1)]);
        // A level opened for an assumption that was true already holds no decision.
        if (first < trail_.size() && vars_[trail_[first].variable()].level == level) {
            assert(vars_[trail_[first].variable()].reason == reason_none);
            out.push_back(~trail_[first]);
        }
    }
}

template <class P>
template <class OnModel>
std::uint64_t solver<P>::enumerate(std::span<const var> projection, std::uint64_t limit, OnModel&& on_model,
                                   std::span<const lit> assumptions) {
    static_assert(std::is_invocable_r_v<bool, OnModel&, const solver&>,
                  "hybrid::sat::solver::enumerate: on_model must be callable as bool(const solver&)");
    std::vector<lit> block;
    std::uint64_t found = 0;
    while (limit == 0 || found < limit) {
        if (solve(assumptions) != result::sat) break;
        ++found;
        const bool more = on_model(static_cast<const solver&>(*this));
        if (projection.empty()) {
            block = model_nogood_;
        } else {
            block.clear();
            for (var v : projection) block.push_back(lit::make(v, model_value(v) == lbool::true_));
        }
        if (!add_clause(block) || !more) break;
    }
    return found;
}

template <class P> std::uint64_t solver<P>::count_models(std::span<const var> projection, std::uint64_t limit) {
    return enumerate(projection, limit, [](const solver&) { return true; });
}

} // namespace hybrid::sat
