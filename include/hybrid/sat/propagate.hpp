#pragma once
// Problem specification, the assignment, and unit propagation with two watched literals
// (Moskewicz et al., Chaff, DAC 2001) and blockers (MiniSat 2.2; Chu, Harwood & Stuckey,
// "Cache conscious data structures for Boolean satisfiability solvers", JSAT 2009).
//
// The watch invariant: an arena clause is watched by its literals 0 and 1, a binary
// clause by both of its literals; once the falsity of a watched literal has been
// propagated, its clause holds a true literal of a level no higher (the blocker or the
// other watch), or propagation has reported the clause as a conflict. Backtracking keeps
// it, so a clause can never be unit or false without its watches knowing.
#include <cassert>

#include "solver.hpp"

namespace hybrid::sat {

// --- construction -----------------------------------------------------------------------------

template <class P> void solver<P>::check_propagator_signatures() {
    if constexpr (!is_plain) {
        static_assert(!detail::names_notify_assignment<P> || hook_assignment,
                      "the propagator's notify_assignment must be callable as void "
                      "notify_assignment(hybrid::sat::solver<P>&, hybrid::sat::lit)");
        static_assert(!detail::names_notify_new_decision_level<P> || hook_new_level,
                      "the propagator's notify_new_decision_level must be callable as void "
                      "notify_new_decision_level(hybrid::sat::solver<P>&)");
        static_assert(!detail::names_notify_backtrack<P> || hook_backtrack,
                      "the propagator's notify_backtrack must be callable as void "
                      "notify_backtrack(hybrid::sat::solver<P>&, int new_level)");
        static_assert(!detail::names_propagate<P> || hook_propagate,
                      "the propagator's propagate must be callable as void propagate(hybrid::sat::solver<P>&)");
        static_assert(!detail::names_check_model<P> || hook_check_model,
                      "the propagator's check_model must be callable as bool check_model(hybrid::sat::solver<P>&)");
    }
}

// --- problem specification --------------------------------------------------------------------

namespace detail {
/// splitmix64 (Steele, Lea & Flood 2014): a tiny, good mixer for the activity jitter.
constexpr std::uint64_t mix(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}
} // namespace detail

template <class P> var solver<P>::new_var() {
    const var v = num_vars();
    assert(v < max_vars); // literal codes must stay below the binary-reason flag (watch.hpp)
    vars_.push_back({0, reason_none});
    values_.push_back(0);
    values_.push_back(0);
    watches_.emplace_back();
    watches_.emplace_back();
    seen_.push_back(0);
    observed_.push_back(0);
    phase_.push_back(config_.default_phase ? 0 : 1);
    // A seed breaks the ties of equal activities differently: the initial order is a
    // pseudo-random permutation instead of the index order.
    activity_.push_back(config_.seed
                            ? static_cast<double>(detail::mix(config_.seed ^ static_cast<std::uint64_t>(v)) >> 11) *
                                  0x1p-53 * 1e-5
                            : 0.0);
    level_stamp_.resize(vars_.size() + 1, 0);
    order_.append(v);
    return v;
}

template <class P> void solver<P>::reserve_vars(var n) {
    while (num_vars() < n) new_var();
}

template <class P> void solver<P>::reserve_capacity(var n) {
    const auto vars = static_cast<std::size_t>(n), codes = 2 * vars;
    vars_.reserve(vars);
    values_.reserve(codes);
    watches_.reserve(codes);
    seen_.reserve(vars);
    observed_.reserve(vars);
    phase_.reserve(vars);
    activity_.reserve(vars);
    level_stamp_.reserve(vars + 1);
    order_.reserve(n);
    // The clauses so far, of the variables so far, foretell those of the rest.
    if (num_vars() > 0) arena_.reserve(arena_.total_words() * vars / static_cast<std::size_t>(num_vars()));
}

template <class P> bool solver<P>::normalise_at_root(std::vector<lit>& literals) const {
    std::sort(literals.begin(), literals.end());
    std::size_t j = 0;
    for (std::size_t i = 0; i < literals.size(); ++i) {
        const lit l = literals[i];
        if (j > 0 && literals[j - 1] == l) continue;      // duplicate
        if (j > 0 && literals[j - 1] == ~l) return false; // tautology: sorting puts x next to ¬x
        const std::int8_t v = values_[l.code];
        if (v != 0 && vars_[l.variable()].level == 0) {
            if (v > 0) return false; // satisfied for ever
            continue;                // false for ever: drop
        }
        literals[j++] = l;
    }
    literals.resize(j);
    return true;
}

template <class P> bool solver<P>::add_clause(std::span<const lit> literals) {
    if (!okay_) return false;
    backtrack(0);
    add_buffer_.assign(literals.begin(), literals.end());
    for (lit l : add_buffer_)
        if (l.variable() >= num_vars()) reserve_vars(l.variable() + 1);
    if (!normalise_at_root(add_buffer_)) return true;
    if (add_buffer_.empty()) return okay_ = false;
    if (add_buffer_.size() == 1) {
        assign(add_buffer_[0], reason_none);
        return okay_ = propagate_units();
    }
    attach(add_buffer_, false, 0);
    return true;
}

/// Requires: at least two literals of distinct variables; literals[0] and literals[1] may be
///           watched (the caller keeps the watch invariant).
/// Ensures:  the clause is watched by literals[0] and literals[1]; the result is the reason
///           that implies literals[0] by it.
template <class P> std::uint32_t solver<P>::attach(std::span<const lit> literals, bool learnt, unsigned lbd) {
    assert(literals.size() >= 2 && literals[0].variable() != literals[1].variable());
    if (!learnt) ++irredundant_clauses_;
    const lit a = literals[0], b = literals[1];
    if (literals.size() == 2) {
        watches_[a.code].push_back({b.code, watcher::binary});
        watches_[b.code].push_back({a.code, watcher::binary});
        return binary_reason(b);
    }
    const clause_ref c = arena_.allocate(literals, learnt, lbd);
    watches_[a.code].push_back({b.code, c});
    watches_[b.code].push_back({a.code, c});
    if (learnt) learnts_.push_back(c);
    return c;
}

// --- the assignment ---------------------------------------------------------------------------

/// Requires: l is unassigned; reason is reason_none, a binary reason whose other literal is
///           false, or an arena clause with l at position 0 (and the rest false: trail_holds).
/// Ensures:  l is true at the current level, last on the trail, not yet propagated.
template <class P> inline void solver<P>::assign(lit l, std::uint32_t reason) {
    assert(values_[l.code] == 0 && values_[l.code ^ 1u] == 0);
    assert(reason == reason_none || (is_binary_reason(reason) ? values_[binary_reason_literal(reason).code] < 0
                                                              : arena_.literal(reason, 0) == l));
    values_[l.code] = 1;
    values_[l.code ^ 1u] = -1;
    const var v = l.variable();
    vars_[v] = {decision_level(), reason};
    trail_.push_back(l);
    if constexpr (hook_assignment) {
        if (observed_[v]) propagator_->notify_assignment(*this, l);
    }
}

/// Requires: the trail is fully propagated (a decision follows propagation).
template <class P> void solver<P>::new_decision_level() {
    assert(queue_head_ == trail_.size());
    trail_limits_.push_back(static_cast<int>(trail_.size()));
    if constexpr (hook_new_level) propagator_->notify_new_decision_level(*this);
}

/// Requires: level >= 0.
/// Ensures:  decision_level() == min(level, the old level); the assignments of the levels
///           above are undone (saving their phases), their variables are back in the order
///           heap and their decision groups open, and the whole remaining trail counts as
///           propagated.
template <class P> void solver<P>::backtrack(int level) {
    assert(level >= 0);
    if (decision_level() <= level) return;
    const std::size_t limit = static_cast<std::size_t>(trail_limits_[level]);
    const bool save = config_.phase_saving, has_groups = !groups_.empty();
    for (std::size_t i = trail_.size(); i-- > limit;) {
        const lit l = trail_[i];
        const var v = l.variable();
        values_[l.code] = 0;
        values_[l.code ^ 1u] = 0;
        if (save) phase_[v] = l.negated();
        if (!order_.contains(v)) order_.insert(v, activity_);
        if (has_groups) groups_.reopen(v);
    }
    trail_.shrink(limit);
    trail_limits_.resize(level);
    queue_head_ = limit;
    assert(trail_.empty() || vars_[trail_.back().variable()].level <= level);
    if constexpr (hook_backtrack) propagator_->notify_backtrack(*this, level);
}

// --- unit propagation -------------------------------------------------------------------------

/// Requires: the watch invariant for trail_[0..queue_head_).
/// Ensures:  true: queue_head_ == trail_.size(), and the watch invariant holds for the whole
///           trail: no clause is unit or false. false: conflict_ names a clause whose
///           literals are all false (conflict_binary_ for a binary one), queue_head_ ==
///           trail_.size(), and every watch list is intact. The arena is never reallocated
///           here, so the raw words stay valid through the loop.
template <class P> bool solver<P>::propagate_units() {
    assert(queue_head_ <= trail_.size());
    std::int8_t* const values = values_.data();
    std::uint64_t propagated = 0;
    bool ok = true;
    while (queue_head_ < trail_.size()) {
        const std::uint32_t false_code = trail_[queue_head_++].code ^ 1u;
        ++propagated;
        std::vector<watcher>& list = watches_[false_code];
        watcher* i = list.data();
        watcher* j = i;
        watcher* const end = i + list.size();
        std::uint32_t* const words = arena_.data();
        while (i != end) {
            const watcher w = *i++;
            const std::int8_t blocker_value = values[w.blocker];
            if (blocker_value > 0) { // satisfied: skip without reading the clause
                *j++ = w;
                continue;
            }
            if (w.is_binary()) {
                *j++ = w;
                if (blocker_value == 0) {
                    assign(lit{w.blocker}, binary_reason(lit{false_code}));
                    continue;
                }
                conflict_binary_[0] = lit{false_code};
                conflict_binary_[1] = lit{w.blocker};
                conflict_ = reason_binary_flag;
                ok = false;
                break;
            }
            assert(w.clause < arena_.total_words() && !arena_.garbage(w.clause));
            std::uint32_t* const header = words + w.clause;
            std::uint32_t* const literals = header + clause_arena::header_words;
            // Keep the false literal at position 1, so that literal 0 is the implied one.
            if (literals[0] == false_code) {
                literals[0] = literals[1];
                literals[1] = false_code;
            }
            assert(literals[1] == false_code); // a clause is watched by its first two literals
            const std::uint32_t first = literals[0];
            if (first != w.blocker && values[first] > 0) {
                *j++ = {first, w.clause};
                continue;
            }
            const std::uint32_t size = header[clause_arena::size_word];
            bool moved = false;
            for (std::uint32_t k = 2; k < size; ++k) {
                if (values[literals[k]] >= 0) {
                    literals[1] = literals[k];
                    literals[k] = false_code;
                    watches_[literals[1]].push_back({first, w.clause});
                    moved = true;
                    break;
                }
            }
            if (moved) continue;
            *j++ = {first, w.clause};
            if (values[first] == 0) {
                assign(lit{first}, w.clause);
                continue;
            }
            conflict_ = w.clause;
            ok = false;
            break;
        }
        if (!ok) {
            while (i != end) *j++ = *i++;
            list.resize(static_cast<std::size_t>(j - list.data()));
            queue_head_ = trail_.size();
            break;
        }
        list.resize(static_cast<std::size_t>(j - list.data()));
    }
    stats_.propagations += propagated;
    assert(queue_head_ == trail_.size());
    assert(ok || conflict_is_false());
    return ok;
}

/// Ensures: as propagate_units, with the propagator's clauses integrated and its propagate
///          called at the fixpoint; false with !okay_ when a clause was empty at level 0.
template <class P> bool solver<P>::propagate() {
    for (;;) {
        if constexpr (hook_clauses) {
            if (pending_next_ < pending_clauses_.size() && !integrate_pending()) return false;
        }
        if (!propagate_units()) return false;
        if constexpr (hook_propagate) {
            propagator_->propagate(*this);
            if (pending_next_ < pending_clauses_.size()) continue;
        }
        return true;
    }
}

} // namespace hybrid::sat
