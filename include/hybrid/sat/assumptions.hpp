#pragma once
// Assumptions as the first decision levels (Eén & Sörensson, "Temporal induction by
// incremental SAT solving", BMC 2003; MiniSat): assumption i is decided at level i+1, an
// assumption already true opens an empty level, and one found false ends the solve with
// unsat. analyze_final then walks the trail back from it and collects the assumptions
// its falsity depends on: failed_assumptions().
#include "solver.hpp"

namespace hybrid::sat {

template <class P> void solver<P>::analyze_final(lit p) {
    failed_.clear();
    failed_.push_back(p);
    if (decision_level() == 0) return;
    seen_[p.variable()] = 1;
    for (std::size_t i = trail_.size(); i-- > static_cast<std::size_t>(trail_limits_[0]);) {
        const lit x = trail_[i];
        const var v = x.variable();
        if (!seen_[v]) continue;
        const std::uint32_t reason = vars_[v].reason;
        if (reason == reason_none) {
            // Below the assumption levels every decision is an assumption.
            failed_.push_back(x);
        } else if (is_binary_reason(reason)) {
            const lit other = binary_reason_literal(reason);
            if (vars_[other.variable()].level > 0) seen_[other.variable()] = 1;
        } else {
            const std::uint32_t size = arena_.size(reason);
            const std::uint32_t* literals = arena_.literals(reason);
            for (std::uint32_t k = 1; k < size; ++k) {
                const var u = lit{literals[k]}.variable();
                if (vars_[u].level > 0) seen_[u] = 1;
            }
        }
        seen_[v] = 0;
    }
    seen_[p.variable()] = 0;
}

} // namespace hybrid::sat
