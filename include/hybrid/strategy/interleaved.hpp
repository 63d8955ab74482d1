#pragma once
// Interleaved: the checks run inside the SAT search, as a propagator of the
// search template (sat/propagator.hpp). Each (ground check, state) pair is a
// slot that watches its input atoms; the moment all inputs are assigned (and
// its guards hold; an input that does not matter — check_input::relevant_if —
// needs no value) the check is evaluated — cached — and a failure becomes the
// nogood over exactly the literals of the inputs that matter, a conflict the search backjumps
// from; the inputs that a check's `explain` hook says do not matter to the
// failure (model/check.hpp) leave the nogood, so that it rules out more. With
// look-ahead, a slot with one input left rules out the failing values of that
// input by propagation. Total assignments are vetted too, and then handed to
// the engine (on_total_assignment), which enumerates plans inside one search
// instead of restarting it after each one.
#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "../encode/encoder.hpp"
#include "../sat/types.hpp"
#include "check_cache.hpp"
#include "explanation_clause.hpp"
#include "pre.hpp"

namespace hybrid::strategy {

template <class D> class check_propagator {
public:
    /// `explain`: widen the nogoods of the checks that have an `explain` hook;
    /// `lift`: add each nogood in every state, not only in the one that failed.
    check_propagator(const model::ground_problem& g, check_cache<D>& cache, std::vector<char> interleaved,
                     std::vector<char> lookahead, bool explain = true, bool lift = false)
        : g_(&g), cache_(&cache), interleaved_(std::move(interleaved)), lookahead_(std::move(lookahead)),
          explain_(g.check_names.size(), 0), lift_(lift) {
        for (std::int32_t c = 0; c < static_cast<std::int32_t>(g.checks.size()); ++c)
            if (explain && cache.explains(c)) explain_[g.checks[c].kind] = 1;
    }

    /// Watch the checks of state t (call once per state, in order).
    template <class Solver> void add_state(Solver& s, const encode::encoder& enc, int t) {
        // The watchers follow the solver's variables: room for all the encoding will have.
        if constexpr (requires { s.var_capacity(); })
            watchers_.reserve(static_cast<std::size_t>(s.var_capacity())); // never shrinks
        for (std::int32_t c = 0; c < static_cast<std::int32_t>(g_->checks.size()); ++c) {
            const auto& gc = g_->checks[c];
            if (!interleaved_[gc.kind]) continue;
            std::int32_t id = static_cast<std::int32_t>(slots_.size());
            slot sl;
            sl.check = c;
            sl.state = t;
            sl.first_value = static_cast<std::int32_t>(values_.size());
            values_.resize(values_.size() + gc.inputs.size(), -1);
            slots_.push_back(sl);
            for (std::size_t gi = 0; gi < gc.guards.size(); ++gi)
                watch(s, enc.state_var(t, gc.guards[gi].index), {id, -1, gc.guards[gi].negated ? 0 : 1});
            for (std::size_t i = 0; i < gc.inputs.size(); ++i) {
                const auto& x = gc.inputs[i];
                if (x.size == 0)
                    watch(s, enc.state_var(t, x.first), {id, static_cast<std::int32_t>(i), -1});
                else
                    for (int v = 0; v < x.size; ++v)
                        watch(s, enc.state_var(t, x.first + v), {id, static_cast<std::int32_t>(i), v});
            }
        }
        encoder_ = &enc;
        states_ = std::max(states_, t + 1);
    }

    // --- the propagator callbacks (sat/propagator.hpp) ---
    template <class Solver> void notify_assignment(Solver& s, sat::lit l) {
        const int level = s.level(l.variable());
        for (const watcher& w : watchers_[l.variable()]) apply(w, l, level);
    }

    template <class Solver> void notify_backtrack(Solver&, int level) {
        while (!trail_.empty() && trail_.back().level > level) {
            const auto e = trail_.back();
            trail_.pop_back();
            slot& sl = slots_[e.slot];
            if (e.input == guard_held) {
                --sl.guards_true;
            } else if (e.input == guard_failed) {
                --sl.guards_false;
            } else {
                values_[sl.first_value + e.input] = -1;
            }
        }
        // Queued slots stay queued: examine() skips those no longer complete.
    }

    template <class Solver> void propagate(Solver& s) {
        while (!queue_.empty()) {
            std::int32_t id = queue_.back();
            queue_.pop_back();
            if (examine(s, id)) return; // a conflict: let the search resolve it first
        }
    }

    template <class Solver> bool check_model(Solver& s) {
        for (std::int32_t id = 0; id < static_cast<std::int32_t>(slots_.size()); ++id)
            if (examine(s, id)) return false;
        return on_total_ ? on_total_(on_total_self_) : true;
    }

    /// Asked about every total assignment that passes the interleaved checks:
    /// true accepts it as the solve's model, false means a falsified clause was
    /// added (the search goes on). Lets the engine enumerate inside one search.
    void on_total_assignment(bool (*f)(void*), void* self) {
        on_total_ = f;
        on_total_self_ = self;
    }

    /// Nogoods of check kind k copied to states other than the failing one (lifting).
    std::uint64_t lifted(std::size_t k) const { return k < lifted_.size() ? lifted_[k] : 0; }

    /// Nogoods added for check kind k.
    std::uint64_t nogoods(std::size_t k) const { return k < nogoods_.size() ? nogoods_[k] : 0; }

private:
    struct slot {
        std::int32_t check = 0, state = 0, first_value = 0;
        int guards_true = 0, guards_false = 0;
    };
    struct watcher {
        std::int32_t slot, input, value; // input -1: a guard
    };
    struct trail_entry {
        std::int32_t slot, input; // input, or guard_held / guard_failed
        int level;
    };
    static constexpr std::int32_t guard_held = -1, guard_failed = -2;

    template <class Solver> void watch(Solver& s, sat::var v, watcher w) {
        if (static_cast<std::size_t>(v) >= watchers_.size()) watchers_.resize(v + 1);
        s.observe(v); // before the watcher exists: its notification of a set value is ours to apply
        watchers_[v].push_back(w);
        // Already assigned (at level 0, by the clauses added so far): apply it now.
        if (s.value(v) != sat::lbool::undef)
            apply(w, s.value(v) == sat::lbool::true_ ? sat::lit::positive(v) : sat::lit::negative(v), s.level(v));
    }

    void apply(const watcher& w, sat::lit l, int level) {
        slot& sl = slots_[w.slot];
        if (w.input < 0) { // a guard: w.value is the value for which it holds
            const bool holds = (l.negated() ? 0 : 1) == w.value;
            ++(holds ? sl.guards_true : sl.guards_false);
            trail_.push_back({w.slot, holds ? guard_held : guard_failed, level});
        } else if (w.value < 0) { // boolean input
            values_[sl.first_value + w.input] = l.negated() ? 0 : 1;
            trail_.push_back({w.slot, w.input, level});
        } else if (!l.negated()) { // functional input: its value atom became true
            values_[sl.first_value + w.input] = w.value;
            trail_.push_back({w.slot, w.input, level});
        } else {
            return;
        }
        const auto& gc = g_->checks[sl.check];
        if (sl.guards_false == 0 && sl.guards_true == static_cast<int>(gc.guards.size())) {
            int m = missing(sl);
            if (m == 0 || (m == 1 && lookahead_[gc.kind])) queue_.push_back(w.slot);
        }
    }

    /// Inputs of the slot still unknown: unassigned and not made irrelevant.
    int missing(const slot& sl) const {
        const auto& gc = g_->checks[sl.check];
        const int* v = values_.data() + sl.first_value;
        int n = 0;
        for (std::size_t i = 0; i < gc.inputs.size(); ++i) {
            int r = gc.inputs[i].relevant_if;
            n += v[i] < 0 && (r < 0 || v[r] != 0);
        }
        return n;
    }

    sat::lit input_lit(const slot& sl, std::size_t i, int value) const {
        const auto& x = g_->checks[sl.check].inputs[i];
        auto l = detail::input_literal(x, value, true);
        return encoder_->state_lit(sl.state, l);
    }

    /// Evaluates a complete slot (or looks ahead on a slot missing one input);
    /// true when it added a conflicting clause.
    template <class Solver> bool examine(Solver& s, std::int32_t id) {
        const slot& sl = slots_[id];
        const auto& gc = g_->checks[sl.check];
        if (sl.guards_false > 0 || sl.guards_true != static_cast<int>(gc.guards.size())) return false;
        const int m = static_cast<int>(gc.inputs.size());
        const int unknown = missing(sl);
        if (unknown > 1 || (unknown == 1 && !lookahead_[gc.kind])) return false;
        vals_.assign(values_.begin() + sl.first_value, values_.begin() + sl.first_value + m);
        int last = -1; // the one unknown input (look-ahead)
        for (int i = 0; i < m; ++i)
            if (vals_[i] < 0) {
                if (gc.relevant(i, vals_))
                    last = i;
                else
                    vals_[i] = 0; // irrelevant: its canonical value
            }
        // The nogood over one state, as model literals in lits_: the negated guards, then
        // every relevant input but the unknown one as "not its value".
        auto nogood_prefix = [&] {
            lits_.clear();
            for (auto g : gc.guards) lits_.push_back(!g);
            for (int i = 0; i < m; ++i)
                if (i != last && gc.relevant(i, vals_))
                    lits_.push_back(detail::input_literal(gc.inputs[i], vals_[i], false));
        };
        // The explained nogood of the complete (failing) vals_: the inputs the
        // explanation drops leave it, the others enter as their values (a
        // learnt clause with a disjunction of atoms per input costs more
        // conflicts than it saves: docs/results.md). The unknown input of a
        // look-ahead enters as its tried value, unless it is dropped.
        auto explained_nogood = [&] {
            const auto no_disjunctions = [](model::literal) { return false; }; // never asked: disjunctions off
            explanation_clause(gc, cache_->explanation(sl.check, vals_), vals_, no_disjunctions, lits_, false);
        };
        auto nogood = [&] {
            if (explain_[gc.kind])
                explained_nogood();
            else
                nogood_prefix();
        };
        if (last < 0) {
            if (cache_->feasible(sl.check, vals_)) return false;
            nogood();
            add_nogood(s, sl);
            return true;
        }
        for (int v = 0; v < gc.inputs[last].domain(); ++v) {
            sat::lit option = input_lit(sl, last, v);
            if (s.value(option) == sat::lbool::false_) continue;
            vals_[last] = v;
            bool ok = cache_->feasible(sl.check, vals_);
            if (!ok) { // with the tried value: it decides which inputs matter
                nogood();
                if (!explain_[gc.kind]) lits_.push_back(detail::input_literal(gc.inputs[last], v, false));
            }
            vals_[last] = -1;
            if (ok) continue;
            add_nogood(s, sl);
            if (s.value(option) == sat::lbool::true_ || falsified(s)) return true;
        }
        return false;
    }

    /// Adds the nogood lits_ over the slot's state (clause_ keeps it, for falsified()),
    /// and, when lifting, over every other state that has the same ground check: the
    /// check is a function of its input alone, so the input fails in every state.
    /// Requires: lits_ is a nogood of ground check sl.check, over model literals.
    /// The slot's own nogood goes first: the solver resolves its conflict before it
    /// integrates the copies, so they enter after the backjump.
    template <class Solver> void add_nogood(Solver& s, const slot& sl) {
        const auto kind = g_->checks[sl.check].kind;
        ++nogoods_[kind];
        to_state(sl.state, clause_);
        s.add_clause_during_search(clause_);
        if (!lift_) return;
        for (int t = 0; t < states_; ++t)
            if (t != sl.state) {
                to_state(t, lifted_clause_);
                s.add_clause_during_search(lifted_clause_);
                ++lifted_[kind];
            }
    }

    void to_state(int t, std::vector<sat::lit>& out) const {
        out.clear();
        for (auto l : lits_) out.push_back(encoder_->state_lit(t, l));
    }

    /// Whether every literal of clause_ is false: a conflict.
    template <class Solver> bool falsified(Solver& s) const {
        for (auto l : clause_)
            if (s.value(l) != sat::lbool::false_) return false;
        return true;
    }

    const model::ground_problem* g_;
    check_cache<D>* cache_;
    const encode::encoder* encoder_ = nullptr;
    std::vector<char> interleaved_, lookahead_;
    std::vector<char> explain_; // per check kind
    bool lift_ = false;
    int states_ = 0; // states added so far: 0..states_-1
    std::vector<slot> slots_;
    std::vector<int> values_;
    std::vector<std::vector<watcher>> watchers_;
    std::vector<trail_entry> trail_;
    std::vector<std::int32_t> queue_;
    std::vector<sat::lit> clause_, lifted_clause_;
    std::vector<model::literal> lits_;
    std::vector<int> vals_;
    std::vector<std::uint64_t> nogoods_ = std::vector<std::uint64_t>(interleaved_.size(), 0);
    std::vector<std::uint64_t> lifted_ = std::vector<std::uint64_t>(interleaved_.size(), 0); // copies, per kind
    bool (*on_total_)(void*) = nullptr; // a plain call, no std::function on every model
    void* on_total_self_ = nullptr;
};

} // namespace hybrid::strategy
