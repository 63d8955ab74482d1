#pragma once
// Whole-structure checks of the solver's invariants, for assert() in debug builds (the
// cheap, local ones are asserted inline where they are used). Each check asserts every
// condition separately, so that a failure names it, and returns true, so that a call site
// reads assert(trail_holds()). Release builds (NDEBUG) compile none of this.
//
//  - The trail (trail_holds, O(trail and reasons)): trail_limits_ is non-decreasing, so the
//    levels along the trail are too; a literal's level is the number of levels opened before
//    it; every trail literal is true; a literal without a reason is a level-0 unit or the
//    first of its level (a decision); a reason's other literals are false at levels no
//    higher, and an arena reason holds the implied literal at position 0 and is live.
//  - The watches (watches_hold, O(watch lists and arena)): every arena clause is watched
//    exactly once by each of its first two literals and nowhere else, and its blocker is
//    one of its literals; every binary clause has its two watchers; and, after propagation,
//    a false watched literal leaves its clause satisfied by a literal of a level no higher
//    (the invariant of integrate.hpp, which keeps backtracking sound).
//  - The conflict (conflict_is_false) and the learnt clause (learnt_clause_holds): see
//    analyze.hpp.
#ifndef NDEBUG
#include <algorithm>
#include <cassert>
#include <initializer_list>
#include <utility>
#include <vector>

#include "solver.hpp"

namespace hybrid::sat {

template <class P> bool solver<P>::trail_holds() const {
    assert(queue_head_ <= trail_.size());
    assert(trail_.size() <= vars_.size());
    for (std::size_t k = 0; k < trail_limits_.size(); ++k) {
        assert(trail_limits_[k] >= (k == 0 ? 0 : trail_limits_[k - 1]));
        assert(static_cast<std::size_t>(trail_limits_[k]) <= trail_.size());
    }
    int level = 0;
    for (std::size_t i = 0; i < trail_.size(); ++i) {
        while (level < decision_level() &&
               static_cast<std::size_t>(trail_limits_[static_cast<std::size_t>(level)]) <= i)
            ++level;
        const lit l = trail_[i];
        const var v = l.variable();
        assert(values_[l.code] == 1 && values_[l.code ^ 1u] == -1);
        assert(vars_[v].level == level);
        assert(!seen_[v]); // marks live only inside an analysis
        const std::uint32_t reason = vars_[v].reason;
        if (reason == reason_none) {
            assert(level == 0 || i == static_cast<std::size_t>(trail_limits_[static_cast<std::size_t>(level - 1)]));
        } else if (is_binary_reason(reason)) {
            const lit other = binary_reason_literal(reason);
            assert(values_[other.code] == -1 && vars_[other.variable()].level <= level);
        } else {
            assert(!arena_.garbage(reason));
            assert(arena_.literal(reason, 0) == l);
            for (std::uint32_t k = 1; k < arena_.size(reason); ++k) {
                const lit other = arena_.literal(reason, k);
                assert(values_[other.code] == -1 && vars_[other.variable()].level <= level);
            }
        }
    }
    return true;
}

template <class P> bool solver<P>::watches_hold() const {
    assert(arena_.layout_holds());
    // A false watched literal is allowed only once its falsity has been propagated.
    const bool propagated = queue_head_ == trail_.size();
    auto satisfied_below = [&](lit watched, auto&& literals) {
        if (values_[watched.code] >= 0 || !propagated) return true;
        const int level = vars_[watched.variable()].level;
        for (lit l : literals)
            if (values_[l.code] > 0 && vars_[l.variable()].level <= level) return true;
        return false;
    };
    // Per arena word: bit 2 on a header, bit 0 once watched by literal 0, bit 1 by literal 1.
    constexpr std::uint8_t header = 4;
    std::vector<std::uint8_t> watched(arena_.total_words(), 0);
    for (std::size_t c = 0; c < arena_.total_words();
         c += clause_arena::header_words + arena_.size(static_cast<clause_ref>(c)))
        watched[c] = header;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> binaries;
    for (std::uint32_t code = 0; code < watches_.size(); ++code) {
        for (const watcher& w : watches_[code]) {
            if (w.is_binary()) {
                assert(w.blocker != code && w.blocker < watches_.size());
                binaries.emplace_back(std::min(code, w.blocker), std::max(code, w.blocker));
                assert(satisfied_below(lit{code}, std::initializer_list<lit>{lit{w.blocker}}));
                continue;
            }
            const clause_ref c = w.clause;
            assert(c < arena_.total_words() && watched[c] & header);
            assert(!arena_.garbage(c));
            const std::uint32_t size = arena_.size(c);
            std::vector<lit> literals;
            for (std::uint32_t k = 0; k < size; ++k) literals.push_back(arena_.literal(c, k));
            const std::uint8_t position = literals[0].code == code ? 1 : literals[1].code == code ? 2 : 0;
            assert(position != 0); // watched by one of its first two literals
            assert(!(watched[c] & position));
            watched[c] |= position;
            assert(std::find(literals.begin(), literals.end(), lit{w.blocker}) != literals.end());
            assert(satisfied_below(lit{code}, literals));
        }
    }
    for (std::size_t c = 0; c < arena_.total_words();
         c += clause_arena::header_words + arena_.size(static_cast<clause_ref>(c)))
        assert(arena_.garbage(static_cast<clause_ref>(c)) || watched[c] == (header | 3));
    // Each binary clause appears once from each side (a clause added twice, twice from each).
    std::sort(binaries.begin(), binaries.end());
    for (std::size_t i = 0; i < binaries.size();) {
        std::size_t j = i;
        while (j < binaries.size() && binaries[j] == binaries[i]) ++j;
        assert((j - i) % 2 == 0);
        i = j;
    }
    return true;
}

template <class P> bool solver<P>::conflict_is_false() const {
    if (is_binary_reason(conflict_)) {
        assert(conflict_ == reason_binary_flag);
        assert(values_[conflict_binary_[0].code] < 0 && values_[conflict_binary_[1].code] < 0);
        return true;
    }
    assert(conflict_ != reason_none);
    for (std::uint32_t k = 0; k < arena_.size(conflict_); ++k) assert(values_[arena_.literal(conflict_, k).code] < 0);
    return true;
}

template <class P> bool solver<P>::learnt_clause_holds(int backjump, unsigned lbd) const {
    const buffer<lit>& out = learnt_clause_;
    const int current = decision_level();
    assert(!out.empty());
    assert(values_[out[0].code] < 0 && vars_[out[0].variable()].level == current);
    std::vector<var> variables;
    std::vector<int> levels;
    for (std::size_t i = 0; i < out.size(); ++i) {
        const var v = out[i].variable();
        assert(values_[out[i].code] < 0);
        assert(vars_[v].level > 0);
        assert(i == 0 || vars_[v].level < current); // the first literal is the only one of the conflict level
        assert(i < 2 || vars_[v].level <= vars_[out[1].variable()].level);
        variables.push_back(v);
        levels.push_back(vars_[v].level);
    }
    assert(backjump == (out.size() == 1 ? 0 : vars_[out[1].variable()].level));
    std::sort(variables.begin(), variables.end());
    assert(std::adjacent_find(variables.begin(), variables.end()) == variables.end());
    std::sort(levels.begin(), levels.end());
    assert(lbd == static_cast<unsigned>(std::unique(levels.begin(), levels.end()) - levels.begin()));
    for (lit l : trail_) assert(!seen_[l.variable()]);
    return true;
}

} // namespace hybrid::sat
#endif
