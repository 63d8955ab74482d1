#pragma once
// Decisions: EVSIDS (Moskewicz et al., Chaff 2001, in MiniSat's exponential form: bump by
// a growing increment instead of decaying every activity), with rescaling before the
// doubles overflow, and phase saving (Pipatsrisawat & Darwiche, SAT 2007).
#include <algorithm>
#include <cassert>

#include "solver.hpp"

namespace hybrid::sat {

template <class P> inline void solver<P>::bump_var(var v) {
    if ((activity_[v] += var_increment_) > 1e100) {
        for (double& a : activity_) a *= 1e-100;
        var_increment_ *= 1e-100;
    }
    if (order_.contains(v)) order_.increased(v, activity_);
}

template <class P> inline void solver<P>::bump_clause(clause_ref c) {
    const float a = arena_.activity(c) + static_cast<float>(clause_increment_);
    arena_.set_activity(c, a);
    if (a > 1e20f) {
        for (clause_ref d : learnts_) arena_.set_activity(d, arena_.activity(d) * 1e-20f);
        clause_increment_ *= 1e-20;
    }
}

template <class P> inline void solver<P>::decay_activities() {
    var_increment_ /= config_.var_decay;
    clause_increment_ /= config_.clause_decay;
}

/// Requires: decision level 0 in `from` (between solves).
template <class P> template <class Q> void solver<P>::adopt_phases(const solver<Q>& from) {
    assert(from.decision_level() == 0);
    const std::size_t n = std::min(phase_.size(), from.phase_.size());
    std::copy(from.phase_.begin(), from.phase_.begin() + static_cast<std::ptrdiff_t>(n), phase_.begin());
}

/// Requires: decision level 0 in both solvers.
template <class P> template <class Q> void solver<P>::adopt_learnts(const solver<Q>& from, unsigned max_lbd) {
    assert(from.decision_level() == 0);
    backtrack(0);
    std::vector<lit> c;
    for (clause_ref r : from.learnts_) {
        if (!okay_) return;
        if (from.arena_.garbage(r) || from.arena_.lbd(r) > max_lbd) continue;
        c.clear();
        bool known = true;
        for (std::uint32_t i = 0; i < from.arena_.size(r); ++i) {
            const lit l = from.arena_.literal(r, i);
            known = known && l.variable() < num_vars();
            c.push_back(l);
        }
        if (!known || !normalise_at_root(c)) continue; // a variable this solver lacks, or satisfied
        if (c.empty()) {
            okay_ = false;
        } else if (c.size() == 1) {
            assign(c[0], reason_none);
            okay_ = propagate_units();
        } else {
            attach(c, true, from.arena_.lbd(r));
        }
    }
}

template <class P> void solver<P>::add_decision_group(std::span<const var> vars) {
    assert(decision_level() == 0);
    for (var v : vars)
        if (v >= num_vars()) reserve_vars(v + 1);
    groups_.add(vars);
}

template <class P> void solver<P>::raise_activity(var v, double a) {
    assert(decision_level() == 0);
    if (activity_[v] >= a) return;
    activity_[v] = a;
    if (order_.contains(v)) order_.increased(v, activity_);
}

/// Requires: decision level 0, so that the trail holds exactly the fixed variables.
/// A variable fixed at level 0 stays assigned for good, yet pick_branch would pop it
/// from the heap at the cost of a sift: MiniSat's rebuildOrderHeap drops such variables
/// once there are many (here: an eighth of the heap fixed since the last time; an
/// encoding's units fix thousands before the first decision).
template <class P> void solver<P>::drop_fixed_from_order() {
    assert(decision_level() == 0);
    const std::size_t fixed = trail_.size();
    if (!groups_.empty() && fixed != groups_fixed_) { // a group is scanned whole at each of its decisions
        groups_.drop([&](var v) { return values_[lit::positive(v).code]; });
        groups_fixed_ = fixed;
    }
    if (fixed - fixed_at_cleanup_ <= order_.size() / 8) return;
    order_.remove_if([&](var v) { return values_[lit::positive(v).code] != 0; }, activity_);
    fixed_at_cleanup_ = fixed;
}

/// Requires: every unassigned variable is in the heap (backtrack reinserts them), and the
/// decision groups' invariant holds (backtrack reopens their groups).
/// A total assignment is known by the trail's length: the heap then holds assigned
/// variables only, and popping each of them (a sift apiece) would find nothing. ALL
/// reaches one total assignment per plan, so that was most of the decision cost of an
/// enumeration; the entries stay, and later pops skip them as before. The decision
/// groups go first; a variable they decide stays in the heap, skipped when popped.
template <class P> lit solver<P>::pick_branch() {
    assert(trail_.size() <= static_cast<std::size_t>(num_vars()));
    if (trail_.size() == static_cast<std::size_t>(num_vars())) return no_lit;
    if (!groups_.empty()) {
        const lit l = groups_.pick(values_.data(), activity_.data(), phase_.data());
        if (l != no_lit) return l;
    }
    while (!order_.empty()) {
        const var v = order_.pop(activity_);
        if (values_[lit::positive(v).code] == 0) return lit::make(v, phase_[v]);
    }
    return no_lit;
}

} // namespace hybrid::sat
