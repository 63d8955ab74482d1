#pragma once
// Clauses added by the propagator (or between solves) through add_clause_during_search,
// and observe(). The integration rules are those of propagator.hpp; they keep the
// watch invariant of propagate.hpp — a watched false literal has the highest level
// among the clause's false literals, and a true watched literal, if any, was assigned
// no later than it — so that backtracking never leaves a unit clause unpropagated
// (the same care as CaDiCaL's external_propagate.cpp).
#include <stdexcept>

#include "solver.hpp"

namespace hybrid::sat {

template <class P> void solver<P>::observe(var v) {
    if (v >= num_vars()) reserve_vars(v + 1);
    if (observed_[v]) return;
    observed_[v] = 1;
    if constexpr (hook_assignment) {
        const std::int8_t x = values_[lit::positive(v).code];
        if (x != 0) propagator_->notify_assignment(*this, lit::make(v, x < 0));
    }
}

template <class P> void solver<P>::add_clause_during_search(std::span<const lit> literals, clause_kind kind) {
    for (lit l : literals)
        if (l.variable() >= num_vars()) reserve_vars(l.variable() + 1);
    pending_literals_.insert(pending_literals_.end(), literals.begin(), literals.end());
    pending_clauses_.push_back({pending_literals_.size(), kind});
}

template <class P> bool solver<P>::pending_has_falsified_clause() const {
    std::size_t begin = pending_next_ == 0 ? 0 : pending_clauses_[pending_next_ - 1].first;
    for (std::size_t k = pending_next_; k < pending_clauses_.size(); ++k) {
        const std::size_t end = pending_clauses_[k].first;
        bool falsified = true;
        for (std::size_t i = begin; i < end && falsified; ++i) falsified = values_[pending_literals_[i].code] < 0;
        if (falsified) return true;
        begin = end;
    }
    return false;
}

template <class P> bool solver<P>::integrate_pending() {
    while (pending_next_ < pending_clauses_.size()) {
        const std::size_t begin = pending_next_ == 0 ? 0 : pending_clauses_[pending_next_ - 1].first;
        const auto [end, kind] = pending_clauses_[pending_next_++];
        integrate_buffer_.assign(pending_literals_.begin() + static_cast<std::ptrdiff_t>(begin),
                                 pending_literals_.begin() + static_cast<std::ptrdiff_t>(end));
        if (!integrate(integrate_buffer_, kind)) {
            if (!okay_ || pending_next_ == pending_clauses_.size()) {
                pending_literals_.clear();
                pending_clauses_.clear();
                pending_next_ = 0;
            }
            return false;
        }
    }
    pending_literals_.clear();
    pending_clauses_.clear();
    pending_next_ = 0;
    return true;
}

template <class P> bool solver<P>::integrate(std::vector<lit>& c, clause_kind kind) {
    const bool learnt = kind == clause_kind::learnt;
    if (!normalise_at_root(c)) return true;
    if (c.empty()) {
        okay_ = false;
        return false;
    }
    if (c.size() == 1) { // a unit holds at level 0
        backtrack(0);
        assign(c[0], reason_none);
        return true;
    }
    // True literals first, then unassigned, then false ones by decreasing level.
    std::sort(c.begin(), c.end(), [this](lit a, lit b) {
        const std::int8_t va = values_[a.code], vb = values_[b.code];
        if (va != vb) return va > vb;
        return va < 0 && vars_[a.variable()].level > vars_[b.variable()].level;
    });
    auto lbd = [&] {
        unsigned unassigned = 0;
        for (lit l : c) unassigned += values_[l.code] == 0;
        return compute_lbd(c, c.size()) + unassigned;
    };
    if (values_[c[1].code] >= 0) { // two non-false literals: watch them
        attach(c, learnt, learnt ? lbd() : 0);
        return true;
    }
    const int second = vars_[c[1].variable()].level; // c[1..] are all false
    const std::int8_t first_value = values_[c[0].code];
    if (first_value > 0 && vars_[c[0].variable()].level <= second) {
        attach(c, learnt, learnt ? lbd() : 0);
        return true;
    }
    if (first_value >= 0 || vars_[c[0].variable()].level > second) {
        // Unit at level `second` (c[0] unassigned, true too late, or the only false
        // literal at the highest level): backjump there and propagate c[0].
        backtrack(second);
        const std::uint32_t reason = attach(c, learnt, learnt ? lbd() : 0);
        assign(c[0], reason);
        return true;
    }
    // At least two literals at the highest level: a genuine conflict there.
    backtrack(vars_[c[0].variable()].level);
    const std::uint32_t reason = attach(c, learnt, learnt ? lbd() : 0);
    if (c.size() == 2) {
        conflict_binary_[0] = c[0];
        conflict_binary_[1] = c[1];
        conflict_ = reason_binary_flag;
    } else {
        conflict_ = reason;
    }
    return false;
}

} // namespace hybrid::sat
