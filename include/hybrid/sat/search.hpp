#pragma once
// The CDCL loop (MiniSat's search/solve_): propagate; on a conflict analyse, backjump and
// learn; otherwise restart or reduce when due, decide the next assumption, else the most
// active variable; with every variable assigned, ask the propagator (if any) to accept.
#include <stdexcept>

#include "solver.hpp"

namespace hybrid::sat {

template <class P> inline bool solver<P>::out_of_budget() const {
    if (conflict_budget_end_ >= 0 && static_cast<std::int64_t>(stats_.conflicts) >= conflict_budget_end_) return true;
    if (config_.interrupt && config_.interrupt->load(std::memory_order_relaxed)) return true;
    if (config_.time_limit > 0 && (stats_.conflicts & 31) == 0 && std::chrono::steady_clock::now() >= deadline_)
        return true;
    return false;
}

template <class P> result solver<P>::solve(std::span<const lit> assumptions) {
    const auto start = std::chrono::steady_clock::now();
    ++stats_.solves;
    model_.clear();
    model_nogood_.clear();
    failed_.clear();
    assumptions_.assign(assumptions.begin(), assumptions.end());
    for (lit a : assumptions_)
        if (a.variable() >= num_vars()) reserve_vars(a.variable() + 1);
    deadline_ = config_.time_limit > 0 ? start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                     std::chrono::duration<double>(config_.time_limit))
                                       : std::chrono::steady_clock::time_point::max();
    conflict_budget_end_ =
        config_.conflict_limit >= 0 ? static_cast<std::int64_t>(stats_.conflicts) + config_.conflict_limit : -1;

    result r = result::unsat;
    if (okay_) {
        backtrack(0);
        drop_fixed_from_order();
        init_restarts();
        r = search();
    }
    if (r == result::sat) {
        model_.resize(vars_.size());
        for (var v = 0; v < num_vars(); ++v) model_[v] = value(v);
        decision_nogood(model_nogood_);
    }
    if (decision_level() > 0)
        backtrack(0);
    else if constexpr (hook_backtrack)
        propagator_->notify_backtrack(*this, 0);
    stats_.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
}

template <class P> result solver<P>::search() {
    if constexpr (!hook_clauses) { // clauses given to add_clause_during_search between solves
        if (pending_next_ < pending_clauses_.size() && !integrate_pending()) return okay_ = false, result::unsat;
    }
    for (;;) {
        if (!propagate()) {
            if (!okay_) return result::unsat;
            ++stats_.conflicts;
            if (decision_level() == 0) {
                okay_ = false;
                return result::unsat;
            }
            unsigned lbd = 0;
            const int level = analyze(lbd);
            on_conflict_for_restart(lbd);
            backtrack(level);
            learn(lbd);
            decay_activities();
            if (out_of_budget()) return result::unknown;
            continue;
        }
        if (restart_due()) restart();
        if (static_cast<std::int64_t>(stats_.conflicts) >= next_reduce_) reduce();

        lit next = no_lit;
        while (static_cast<std::size_t>(decision_level()) < assumptions_.size()) {
            const lit a = assumptions_[static_cast<std::size_t>(decision_level())];
            const std::int8_t x = values_[a.code];
            if (x > 0) {
                new_decision_level(); // already true: an empty level keeps levels and assumptions aligned
            } else if (x < 0) {
                analyze_final(a);
                return result::unsat;
            } else {
                next = a;
                break;
            }
        }
        if (next == no_lit) {
            next = pick_branch();
            if (next == no_lit) {
                if constexpr (hook_check_model) {
                    const bool accepted = propagator_->check_model(*this);
                    if (!accepted && !pending_has_falsified_clause()) {
                        pending_literals_.clear();
                        pending_clauses_.clear();
                        pending_next_ = 0;
                        backtrack(0);
                        throw std::logic_error("hybrid::sat::solver: the propagator's check_model refused a model "
                                               "without adding a clause false under it");
                    }
                    if (pending_next_ < pending_clauses_.size()) continue;
                }
                return result::sat;
            }
        }
        ++stats_.decisions;
        new_decision_level();
        assign(next, reason_none);
    }
}

} // namespace hybrid::sat
