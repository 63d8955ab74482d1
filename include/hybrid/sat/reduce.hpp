#pragma once
// Learnt-clause reduction in three tiers (CaDiCaL, after Chanseok Oh, "Between SAT and
// UNSAT: the fundamental difference in CDCL SAT", SAT 2015): core clauses (lbd <= core_lbd,
// Glucose's "glue clauses") are kept for ever; tier-2 clauses (lbd <= tier2_lbd) are kept
// while they keep taking part in conflicts; the remaining, local clauses are sorted by
// lbd then activity and the worse half is deleted. A clause that is the reason of an
// assignment is never deleted. Binary learnt clauses live in the watch lists and are
// always kept. The schedule is Glucose's: first after reduce_first conflicts, then at
// intervals growing by reduce_increment.
#include <cassert>

#include "solver.hpp"

namespace hybrid::sat {

/// Whether c is the reason of its literal 0, which assign put there (trail_holds).
template <class P> inline bool solver<P>::locked(clause_ref c) const {
    const lit first = arena_.literal(c, 0);
    return values_[first.code] > 0 && vars_[first.variable()].reason == c;
}

/// Requires: the trail is propagated to a fixpoint (between conflicts, before a decision);
///           learnts_ lists exactly the learnt arena clauses.
/// Ensures:  core clauses, used tier-2 clauses and reasons survive; the arena holds no
///           garbage; every reference (watches, learnts_, reasons) names the same clause as
///           before; the trail and watch invariants still hold.
template <class P> void solver<P>::reduce() {
    assert(queue_head_ == trail_.size());
    ++stats_.reductions;
    reduce_candidates_.clear();
    for (clause_ref c : learnts_) {
        const unsigned lbd = arena_.lbd(c);
        if (lbd <= config_.core_lbd) continue;
        if (arena_.used(c)) { // took part in a conflict since the last reduction
            arena_.set_used(c, false);
            if (lbd <= config_.tier2_lbd) continue;
        }
        reduce_candidates_.push_back(c);
    }
    std::sort(reduce_candidates_.begin(), reduce_candidates_.end(), [this](clause_ref a, clause_ref b) {
        const unsigned la = arena_.lbd(a), lb = arena_.lbd(b);
        if (la != lb) return la > lb;
        return arena_.activity(a) < arena_.activity(b);
    });
    const std::size_t target = reduce_candidates_.size() / 2;
    for (std::size_t i = 0; i < target; ++i) {
        const clause_ref c = reduce_candidates_[i];
        if (locked(c)) continue;
        arena_.mark_garbage(c);
        ++stats_.removed_clauses;
    }
    collect_garbage();
    assert(arena_.wasted_words() == 0);
    assert(trail_holds());
    assert(watches_hold());
    reduce_interval_ += config_.reduce_increment;
    next_reduce_ = static_cast<std::int64_t>(stats_.conflicts) + reduce_interval_;
}

/// Requires: no clause marked garbage is a reason (locked).
/// Ensures:  the garbage clauses are gone from the watches, learnts_ and the arena, and the
///           references to live clauses are forwarded to their new offsets.
template <class P> void solver<P>::collect_garbage() {
    if (arena_.wasted_words() == 0) return;
    for (auto& list : watches_)
        std::erase_if(list, [this](const watcher& w) { return !w.is_binary() && arena_.garbage(w.clause); });
    std::erase_if(learnts_, [this](clause_ref c) { return arena_.garbage(c); });
    // Compaction keeps the clause order and moves nothing before the first garbage
    // clause (the encoding's clauses, mostly: learnt ones come later), so a forwarding
    // table indexed by old offsets covers only the moved part; it is a flat vector
    // reused across reductions.
    std::vector<clause_ref>& forward = reduce_candidates_;
#ifndef NDEBUG
    constexpr clause_ref not_forwarded = ~clause_ref{0}; // a reference to garbage, or to no header
#else
    constexpr clause_ref not_forwarded = 0;
#endif
    const auto moved = static_cast<clause_ref>(arena_.first_garbage());
    forward.assign(arena_.total_words() - moved, clause_ref{not_forwarded});
    arena_.compact([&](clause_ref from, clause_ref to) { forward[from - moved] = to; });
    auto forwarded = [&](clause_ref& c) {
        if (c < moved) return;
        c = forward[c - moved];
        assert(c != not_forwarded); // a reference to garbage (a reason: a deleted one)
    };
    for (auto& list : watches_)
        for (watcher& w : list)
            if (!w.is_binary()) forwarded(w.clause);
    for (clause_ref& c : learnts_) forwarded(c);
    for (lit l : trail_) {
        std::uint32_t& r = vars_[l.variable()].reason;
        if (r != reason_none && !is_binary_reason(r)) forwarded(r);
    }
    forward.clear();
}

} // namespace hybrid::sat
