#pragma once
// Conflict analysis: first-UIP learning (Marques-Silva & Sakallah, GRASP 1999; Zhang et
// al., ICCAD 2001), recursive clause minimisation (Sörensson & Biere, SAT 2009; MiniSat's
// litRedundant with abstract levels), and the literal block distance of Glucose
// (Audemard & Simon, IJCAI 2009), also updated on the learnt clauses met during analysis.
#include <cassert>

#include "solver.hpp"

namespace hybrid::sat {

template <class P> template <class Literals> unsigned solver<P>::compute_lbd(const Literals& literals, std::size_t n) {
    if (++lbd_stamp_ == 0) { // wrapped: forget every old stamp
        std::fill(level_stamp_.begin(), level_stamp_.end(), 0);
        lbd_stamp_ = 1;
    }
    unsigned lbd = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const lit l{literals[i]};
        if (values_[l.code] == 0) continue;
        const int lv = vars_[l.variable()].level;
        if (level_stamp_[lv] != lbd_stamp_) {
            level_stamp_[lv] = lbd_stamp_;
            ++lbd;
        }
    }
    return lbd;
}

/// Requires: decision_level() > 0; conflict_ names a clause false under the assignment
///           (conflict_is_false); the trail is consistent (trail_holds), so every implied
///           literal's reason holds it at position 0; seen_ is clear.
/// Ensures:  learnt_clause_ is implied by the clauses, false under the assignment, without
///           level-0 literals or repeated variables: out[0] is the negated first UIP, the
///           only literal of the conflict level; out[1], if any, has the highest level of
///           the rest, which is the returned backjump level (0 for a unit); lbd is the
///           number of distinct levels in the clause; seen_ is clear again.
template <class P> int solver<P>::analyze(unsigned& lbd) {
    assert(decision_level() > 0);
    assert(conflict_is_false());
    assert(trail_holds());
    buffer<lit>& out = learnt_clause_;
    out.clear();
    out.push_back(no_lit); // room for the asserting literal
    const int current = decision_level();
    int path = 0; // literals of the current level still to resolve
    std::size_t index = trail_.size();
    lit p = no_lit;
    std::uint32_t reason = conflict_;

    auto visit = [&](lit q) {
        const var v = q.variable();
        if (seen_[v] || vars_[v].level == 0) return;
        seen_[v] = 1;
        bump_var(v);
        if (vars_[v].level >= current)
            ++path;
        else
            out.push_back(q);
    };

    for (;;) {
        assert(reason != reason_none); // every literal resolved before the UIP is implied
        if (is_binary_reason(reason)) {
            if (p == no_lit) {
                visit(conflict_binary_[0]);
                visit(conflict_binary_[1]);
            } else {
                visit(binary_reason_literal(reason));
            }
        } else {
            const clause_ref c = reason;
            assert(p == no_lit || arena_.literal(c, 0) == p);
            const std::uint32_t size = arena_.size(c);
            const std::uint32_t* literals = arena_.literals(c);
            if (arena_.learnt(c)) {
                bump_clause(c);
                arena_.set_used(c, true);
                // Glucose: a clause that proves useful with fewer levels than when it
                // was learnt moves to a better tier.
                if (arena_.lbd(c) > config_.core_lbd) {
                    const unsigned now = compute_lbd(literals, size);
                    if (now < arena_.lbd(c)) arena_.set_lbd(c, now);
                }
            }
            for (std::uint32_t k = p == no_lit ? 0 : 1; k < size; ++k) visit(lit{literals[k]});
        }
        assert(index > 0);
        do --index;
        while (!seen_[trail_[index].variable()]); // stops: the conflict level has a seen literal left
        p = trail_[index];
        seen_[p.variable()] = 0;
        if (--path == 0) break;
        reason = vars_[p.variable()].reason;
    }
    out[0] = ~p;

    // Minimisation: drop every literal implied by the others (MiniSat's ccmin_mode 2).
    analyze_toclear_.assign(out.begin(), out.end());
    std::uint32_t abstract_levels = 0;
    for (std::size_t i = 1; i < out.size(); ++i) abstract_levels |= abstract_level(out[i].variable());
    std::size_t j = 1;
    for (std::size_t i = 1; i < out.size(); ++i)
        if (vars_[out[i].variable()].reason == reason_none || !lit_redundant(out[i], abstract_levels))
            out[j++] = out[i];
    stats_.minimised_literals += out.size() - j;
    out.shrink(j);
    for (lit l : analyze_toclear_) seen_[l.variable()] = 0;

    lbd = compute_lbd(out, out.size());
    if (out.size() == 1) {
        assert(learnt_clause_holds(0, lbd));
        return 0;
    }
    // The literal of the highest remaining level goes to position 1: it is watched.
    std::size_t max_i = 1;
    for (std::size_t i = 2; i < out.size(); ++i)
        if (vars_[out[i].variable()].level > vars_[out[max_i].variable()].level) max_i = i;
    std::swap(out[1], out[max_i]);
    assert(learnt_clause_holds(vars_[out[1].variable()].level, lbd));
    return vars_[out[1].variable()].level;
}

/// Requires: p is in the learnt clause and has a reason; seen_ marks the clause's literals.
/// Ensures:  true when p is implied by the other literals of the clause (through reasons, or
///           level 0); the literals found redundant on the way stay marked in seen_ and are
///           listed in analyze_toclear_, and on false the marks of this call are undone.
template <class P> bool solver<P>::lit_redundant(lit p, std::uint32_t abstract_levels) {
    assert(vars_[p.variable()].reason != reason_none && seen_[p.variable()]);
    // Depth-first search through the reasons: p is redundant when every path ends in
    // literals of the clause (seen_) or at level 0. A literal whose level does not occur
    // in the clause (abstract_levels, a 32-bit Bloom filter) can never be redundant.
    analyze_stack_.clear();
    analyze_stack_.push_back(p);
    const std::size_t top = analyze_toclear_.size();
    auto check = [&](lit l) {
        const var v = l.variable();
        if (seen_[v] || vars_[v].level == 0) return true;
        if (vars_[v].reason != reason_none && (abstract_level(v) & abstract_levels)) {
            seen_[v] = 1;
            analyze_stack_.push_back(l);
            analyze_toclear_.push_back(l);
            return true;
        }
        for (std::size_t k = top; k < analyze_toclear_.size(); ++k) seen_[analyze_toclear_[k].variable()] = 0;
        analyze_toclear_.shrink(top);
        return false;
    };
    while (!analyze_stack_.empty()) {
        const lit q = analyze_stack_.back();
        analyze_stack_.pop_back();
        const std::uint32_t reason = vars_[q.variable()].reason;
        assert(reason != reason_none);
        if (is_binary_reason(reason)) {
            if (!check(binary_reason_literal(reason))) return false;
        } else {
            assert(arena_.literal(reason, 0) == ~q);
            const std::uint32_t size = arena_.size(reason);
            const std::uint32_t* literals = arena_.literals(reason);
            for (std::uint32_t k = 1; k < size; ++k)
                if (!check(lit{literals[k]})) return false;
        }
    }
    return true;
}

/// Requires: analyze's clause, after backtracking to its backjump level: out[0] unassigned,
///           the rest false, out[1] at the current level.
/// Ensures:  the clause is stored (a unit only as the level-0 assignment) and out[0] is true
///           with it as reason, so the watch invariant holds.
template <class P> void solver<P>::learn(unsigned lbd) {
    const buffer<lit>& out = learnt_clause_;
    assert(values_[out[0].code] == 0);
    assert(out.size() == 1 ? decision_level() == 0
                           : values_[out[1].code] < 0 && vars_[out[1].variable()].level == decision_level());
    ++stats_.learnt_clauses;
    stats_.learnt_literals += out.size();
    if (out.size() == 1) {
        assign(out[0], reason_none);
        return;
    }
    const std::uint32_t reason = attach(out, true, lbd);
    if (!is_binary_reason(reason)) bump_clause(reason);
    assign(out[0], reason);
}

} // namespace hybrid::sat
