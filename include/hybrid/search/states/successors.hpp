#pragma once
// The transition relation of the ground problem, on variable values, with
// exactly the plan semantics of the SAT encoding (encode/encoder.hpp): a step
// is any set of enabled actions (the empty set included) that satisfies every
// step clause, the at-most-one / at-least-one action groups and the
// exclusions; its successor applies every effect whose action is in the step
// and whose conditions hold, two disagreeing effects make the step invalid,
// everything else keeps its value (the frame axioms), and the successor must
// satisfy the invariants and the at-most-one constraints of a state.
//
// Clauses are indexed so that a state costs time for what is true in it, not
// for every clause: a clause's state part is false only when each of its
// "x != v" tests fails, i.e. when x == v, so it is looked up under that fact;
// clauses with "x == v" tests only count, per action, how many of them some
// true fact satisfies.
#include <algorithm>
#include <cassert>
#include <cstdint>
#include <string>
#include <vector>

#include "../../error.hpp"
#include "../../model/ground.hpp"
#include "../../model/state_variables.hpp"

namespace hybrid::search::states {

class successor_generator {
    using var_test = model::var_test;
    struct clause {
        std::vector<var_test> tests;       ///< the state part
        std::vector<std::int32_t> absent;  ///< actions whose absence satisfies it
        std::vector<std::int32_t> present; ///< actions whose presence satisfies it
        bool unit() const { return absent.size() == 1 && present.empty(); }
    };

public:
    successor_generator(const model::ground_problem& g, const model::state_variables& vars)
        : g_(&g), vars_(&vars), nx_(vars.size()) {
        const std::int32_t na = g.num_actions;
        for (const auto& e : g.effects)
            if (!vars.is_boolean(vars.var_of(e.target.index)) && e.target.negated)
                throw usage_error("effect of " + g.action_names[e.action] + " makes " + g.atom_names[e.target.index] +
                                  " false: a functional fluent changes by getting a new value");
        // Step clauses.
        by_fact_.resize(vars.num_facts());
        eq_occ_.resize(vars.num_facts());
        eq_need_.assign(na, 0);
        never_.assign(na, 0);
        for (std::int32_t a = 0; a < na; ++a) never_[a] = !g.enabled[a];
        for (const auto& lits : g.step_clauses) {
            clause c;
            for (auto l : lits) {
                if (g.is_action(l))
                    (l.negated ? c.absent : c.present).push_back(l.index - g.num_atoms);
                else
                    c.tests.push_back(vars.test(l));
            }
            const auto id = static_cast<std::int32_t>(clauses_.size());
            auto ne = std::find_if(c.tests.begin(), c.tests.end(), [](const var_test& t) { return !t.eq; });
            if (c.tests.empty()) {
                if (c.unit())
                    never_[c.absent[0]] = 1;
                else
                    static_residual_.push_back(id);
            } else if (ne != c.tests.end()) {
                by_fact_[vars.fact(ne->var, ne->value)].push_back(id);
            } else if (c.unit()) {
                ++eq_need_[c.absent[0]];
                for (const auto& t : c.tests) eq_occ_[vars.fact(t.var, t.value)].push_back(id);
            } else {
                eq_general_.push_back(id);
            }
            clauses_.push_back(std::move(c));
        }
        // Action groups.
        groups_of_.resize(na);
        for (std::size_t k = 0; k < g.action_groups.size(); ++k) {
            for (auto a : g.action_groups[k].actions) groups_of_[a].push_back(static_cast<std::int32_t>(k));
            if (g.action_groups[k].at_least_one) required_.push_back(static_cast<std::int32_t>(k));
        }
        exclusive_.resize(g.action_groups.size());
        for (auto [a, b] : g.exclusive_groups) {
            exclusive_[a].push_back(b);
            exclusive_[b].push_back(a);
        }
        members_.assign(g.action_groups.size(), 0);
        amo_key_.assign(na, -1); // actions without an at-most-one group: -1, each its own block
        for (std::int32_t a = 0; a < na; ++a)
            for (auto k : groups_of_[a])
                if (g.action_groups[k].at_most_one) {
                    amo_key_[a] = k;
                    break;
                }
        // Block order: by first at-most-one group, then by id.
        std::vector<std::int32_t> order(na);
        for (std::int32_t a = 0; a < na; ++a) order[a] = a;
        std::stable_sort(order.begin(), order.end(),
                         [&](std::int32_t a, std::int32_t b) { return amo_key_[a] < amo_key_[b]; });
        block_rank_.assign(na, 0);
        for (std::int32_t r = 0; r < na; ++r) block_rank_[order[r]] = r;
        for (auto a : order)
            if (!never_[a] && eq_need_[a] == 0) free_actions_.push_back(a);
        // Effects: unconditional, indexed by their first "x == v" condition, or the rest.
        effects_.resize(na);
        for (std::size_t e = 0; e < g.effects.size(); ++e) {
            const auto& eff = g.effects[e];
            effect_entry en{vars.test(eff.target), {}};
            for (auto l : eff.conditions) en.conditions.push_back(vars.test(l));
            auto& ae = effects_[eff.action];
            auto eq = std::find_if(en.conditions.begin(), en.conditions.end(), [](const var_test& t) { return t.eq; });
            if (en.conditions.empty())
                ae.always.push_back(en.target);
            else if (eq != en.conditions.end())
                ae.indexed.push_back({vars.fact(eq->var, eq->value), eq->var, std::move(en)});
            else
                ae.other.push_back(std::move(en));
        }
        for (auto& ae : effects_) {
            std::sort(ae.indexed.begin(), ae.indexed.end(),
                      [](const auto& x, const auto& y) { return x.fact < y.fact; });
            for (const auto& ix : ae.indexed)
                if (ae.vars.empty() || ae.vars.back() != ix.var) ae.vars.push_back(ix.var);
            std::sort(ae.vars.begin(), ae.vars.end());
            ae.vars.erase(std::unique(ae.vars.begin(), ae.vars.end()), ae.vars.end());
        }
        // State constraints.
        inv_by_fact_.resize(vars.num_facts());
        for (const auto& lits : g.invariants) {
            std::vector<var_test> tests;
            for (auto l : lits) tests.push_back(vars.test(l));
            const auto id = static_cast<std::int32_t>(invariants_.size());
            auto ne = std::find_if(tests.begin(), tests.end(), [](const var_test& t) { return !t.eq; });
            if (ne != tests.end())
                inv_by_fact_[vars.fact(ne->var, ne->value)].push_back(id);
            else
                inv_general_.push_back(id);
            invariants_.push_back(std::move(tests));
        }
        for (const auto& amo : g.state_at_most_one) {
            std::vector<var_test> tests;
            for (auto l : amo) tests.push_back(vars.test(l));
            at_most_one_.push_back(std::move(tests));
        }
        // The same constraints under every variable that can falsify them, for changed_state_ok.
        inv_falsified_by_.resize(vars.num_facts());
        inv_of_var_.resize(nx_);
        amo_of_var_.resize(nx_);
        for (std::size_t id = 0; id < invariants_.size(); ++id) {
            std::vector<std::int32_t> eq_vars;
            for (const auto& t : invariants_[id]) {
                if (t.eq)
                    eq_vars.push_back(t.var);
                else
                    inv_falsified_by_[vars.fact(t.var, t.value)].push_back(static_cast<std::int32_t>(id));
            }
            std::sort(eq_vars.begin(), eq_vars.end());
            eq_vars.erase(std::unique(eq_vars.begin(), eq_vars.end()), eq_vars.end());
            for (auto x : eq_vars) inv_of_var_[x].push_back(static_cast<std::int32_t>(id));
        }
        for (std::size_t id = 0; id < at_most_one_.size(); ++id) {
            std::vector<std::int32_t> in;
            for (const auto& t : at_most_one_[id]) in.push_back(t.var);
            std::sort(in.begin(), in.end());
            in.erase(std::unique(in.begin(), in.end()), in.end());
            for (auto x : in) amo_of_var_[x].push_back(static_cast<std::int32_t>(id));
        }
        for (const auto& lits : g.goal) {
            std::vector<var_test> tests;
            for (auto l : lits) tests.push_back(vars.test(l));
            goal_.push_back(std::move(tests));
        }
        clause_stamp_.assign(clauses_.size(), 0);
        action_stamp_.assign(na, 0);
        eq_count_.assign(na, 0);
        forbidden_.assign(na, 0);
        fired_stamp_.assign(na, 0);
        fired_.resize(na);
        changes_.assign(na, 0);
        on_.assign(na, 0);
        set_stamp_.assign(nx_, 0);
        set_value_.assign(nx_, 0);
        next_.assign(nx_, 0);
    }

    std::int32_t num_vars() const { return nx_; }

    bool goal_holds(const std::int32_t* v) const { return all_hold(goal_, v); }

    /// Invariants and the at-most-one constraints of one state.
    bool state_ok(const std::int32_t* v) const {
        for (std::int32_t x = 0; x < nx_; ++x)
            for (auto id : inv_by_fact_[vars_->fact(x, v[x])])
                if (!any_holds(invariants_[id], v)) return false;
        for (auto id : inv_general_)
            if (!any_holds(invariants_[id], v)) return false;
        for (const auto& amo : at_most_one_) {
            int n = 0;
            for (const auto& t : amo) n += t.holds(v);
            if (n > 1) return false;
        }
        return true;
    }

    /// Admissible distances to the goal, one per fact of the state variables
    /// (model::unreachable: none), for the budget of expand.
    void set_fact_distances(std::vector<int> distances) { fact_distance_ = std::move(distances); }

    /// Calls f(step, next) for every valid step from v whose successor satisfies
    /// the state constraints; step lists the actions in increasing id order,
    /// next points at the successor's values (both valid during the call only).
    /// With a budget (set_fact_distances first), the steps whose successor has
    /// a fact farther than `budget` from the goal may be left out: an action
    /// with an effect in v that sets such a fact is, since every step with it
    /// either has disagreeing effects or leads there.
    template <class F> void expand(const std::int32_t* v, F&& f, int budget = no_budget) {
        ++stamp_;
        residual_.clear();
        candidates_.clear();
        // Clauses whose state part is false here.
        auto violated = [&](std::int32_t id) {
            const clause& c = clauses_[id];
            if (any_holds(c.tests, v)) return;
            if (c.unit())
                forbidden_[c.absent[0]] = stamp_;
            else
                residual_.push_back(id);
        };
        for (std::int32_t x = 0; x < nx_; ++x) {
            const std::int32_t fact = vars_->fact(x, v[x]);
            for (auto id : by_fact_[fact]) violated(id);
            for (auto id : eq_occ_[fact]) {
                if (clause_stamp_[id] == stamp_) continue;
                clause_stamp_[id] = stamp_;
                const auto a = clauses_[id].absent[0];
                if (action_stamp_[a] != stamp_) action_stamp_[a] = stamp_, eq_count_[a] = 0, touched_.push_back(a);
                ++eq_count_[a];
            }
        }
        for (auto id : eq_general_) violated(id);
        for (auto id : static_residual_) residual_.push_back(id);
        // The actions without "x == v" preconditions, and those whose all hold here, in block order.
        auto consider = [&](std::int32_t a) {
            if (never_[a] || forbidden_[a] == stamp_) return;
            if (budget != no_budget && too_far(a, v, budget)) return;
            candidates_.push_back(a);
        };
        for (auto a : touched_)
            if (eq_count_[a] == eq_need_[a]) consider(a);
        touched_.clear();
        std::sort(candidates_.begin(), candidates_.end(),
                  [&](std::int32_t a, std::int32_t b) { return block_rank_[a] < block_rank_[b]; });
        const std::size_t touched_end = candidates_.size();
        for (auto a : free_actions_) consider(a);
        std::inplace_merge(candidates_.begin(), candidates_.begin() + static_cast<std::ptrdiff_t>(touched_end),
                           candidates_.end(),
                           [&](std::int32_t a, std::int32_t b) { return block_rank_[a] < block_rank_[b]; });
        step_.clear();
        if (!must_change(v, budget)) return;
        make_blocks();
        choose(0, v, f, 0);
    }

    /// The successor of v by `step` (a valid step), or false when effects disagree.
    bool apply(const std::int32_t* v, const std::vector<std::int32_t>& step, std::vector<std::int32_t>& out) {
        ++stamp_;
        if (!successor(v, step)) return false;
        out = next_;
        return true;
    }

    static constexpr int no_budget = -1;

private:
    /// The variables (up to 64 of them) whose value in v is farther than the budget
    /// from the goal must change in the step: must_ gets a bit per such variable and
    /// changes_[a] the bits of those each candidate a changes. False when some
    /// such variable cannot change.
    bool must_change(const std::int32_t* v, int budget) {
        must_ = 0;
        if (budget == no_budget) return true;
        must_vars_.clear();
        for (std::int32_t x = 0; x < nx_; ++x)
            if (fact_distance_[vars_->fact(x, v[x])] > budget) {
                if (must_vars_.size() == 64) break; // the others are left to the caller's bound
                must_ |= std::uint64_t{1} << must_vars_.size();
                must_vars_.push_back(x);
            }
        if (must_ == 0) return true;
        std::uint64_t reachable = 0;
        for (auto a : candidates_) {
            std::uint64_t m = 0;
            for (const auto& t : fired(a, v))
                for (std::size_t k = 0; k < must_vars_.size(); ++k)
                    if (t.var == must_vars_[k] && t.value != v[t.var]) m |= std::uint64_t{1} << k;
            changes_[a] = m;
            reachable |= m;
        }
        return (reachable & must_) == must_;
    }

    bool too_far(std::int32_t a, const std::int32_t* v, int budget) {
        assert(fact_distance_.size() == static_cast<std::size_t>(vars_->num_facts()));
        for (const auto& t : fired(a, v))
            if (fact_distance_[vars_->fact(t.var, t.value)] > budget) return true;
        return false;
    }

    struct effect_entry {
        var_test target;
        std::vector<var_test> conditions;
    };
    struct indexed_effect {
        std::int32_t fact, var;
        effect_entry effect;
    };
    struct action_effects {
        std::vector<var_test> always;
        std::vector<indexed_effect> indexed;
        std::vector<effect_entry> other;
        std::vector<std::int32_t> vars; ///< the variables the index is over
    };

    static bool any_holds(const std::vector<var_test>& tests, const std::int32_t* v) {
        for (const auto& t : tests)
            if (t.holds(v)) return true;
        return false;
    }
    static bool all_hold(const std::vector<std::vector<var_test>>& clauses, const std::int32_t* v) {
        for (const auto& c : clauses)
            if (!any_holds(c, v)) return false;
        return true;
    }

    /// Every valid action set over the candidates, each once: a node of the
    /// recursion is a set (checked as a step), extended by actions of later
    /// blocks only. Candidates of one at-most-one group form one block, so a
    /// block whose group is used or excluded is skipped whole.
    template <class F> void choose(std::size_t block, const std::int32_t* v, F& f, std::uint64_t changed) {
        if ((changed & must_) == must_) leaf(v, f);
        for (std::size_t b = block; b < blocks_.size(); ++b) {
            const std::int32_t k = block_group_[b];
            if (k >= 0 && blocked(k)) continue;
            for (std::uint32_t i = block_begin_[b]; i < block_begin_[b + 1]; ++i) {
                const std::int32_t a = candidates_[i];
                if (!addable(a)) continue;
                for (auto g : groups_of_[a]) ++members_[g];
                on_[a] = 1;
                step_.push_back(a);
                choose(b + 1, v, f, changed | changes_[a]);
                step_.pop_back();
                on_[a] = 0;
                for (auto g : groups_of_[a]) --members_[g];
            }
        }
    }
    bool blocked(std::int32_t k) const {
        if (members_[k] && g_->action_groups[k].at_most_one) return true;
        for (auto k2 : exclusive_[k])
            if (members_[k2]) return true;
        return false;
    }
    bool addable(std::int32_t a) const {
        for (auto k : groups_of_[a])
            if (blocked(k)) return false;
        return true;
    }
    /// Cuts the candidates, in block order, into blocks.
    void make_blocks() {
        blocks_.clear();
        block_group_.clear();
        block_begin_.clear();
        for (std::uint32_t i = 0; i < candidates_.size(); ++i) {
            const std::int32_t k = amo_key_[candidates_[i]];
            if (k < 0 || i == 0 || amo_key_[candidates_[i - 1]] != k) {
                blocks_.push_back(static_cast<std::int32_t>(blocks_.size()));
                block_group_.push_back(k);
                block_begin_.push_back(i);
            }
        }
        block_begin_.push_back(static_cast<std::uint32_t>(candidates_.size()));
    }

    template <class F> void leaf(const std::int32_t* v, F& f) {
        for (auto k : required_)
            if (!members_[k]) return;
        for (auto id : residual_) {
            const clause& c = clauses_[id];
            bool sat = false;
            for (auto a : c.absent) sat = sat || !on_[a];
            for (auto a : c.present) sat = sat || on_[a];
            if (!sat) return;
        }
        if (!successor(v, step_)) return;
        if (!changed_state_ok(v, next_.data())) return;
        sorted_.assign(step_.begin(), step_.end());
        std::sort(sorted_.begin(), sorted_.end());
        f(static_cast<const std::vector<std::int32_t>&>(sorted_), static_cast<const std::int32_t*>(next_.data()));
    }

    /// state_ok(next), given that v (its predecessor) satisfies it: a constraint
    /// that next breaks has a variable that changed and falsifies it.
    bool changed_state_ok(const std::int32_t* v, const std::int32_t* next) const {
        assert(state_ok(v));
        for (std::int32_t x = 0; x < nx_; ++x) {
            if (next[x] == v[x]) continue;
            for (auto id : inv_falsified_by_[vars_->fact(x, next[x])])
                if (!any_holds(invariants_[id], next)) return false;
            for (auto id : inv_of_var_[x])
                if (!any_holds(invariants_[id], next)) return false;
            for (auto id : amo_of_var_[x]) {
                int n = 0;
                for (const auto& t : at_most_one_[id]) n += t.holds(next);
                if (n > 1) return false;
            }
        }
        return true;
    }

    /// The effects of action a that fire in v (computed once per state).
    const std::vector<var_test>& fired(std::int32_t a, const std::int32_t* v) {
        auto& out = fired_[a];
        if (fired_stamp_[a] == stamp_) return out;
        fired_stamp_[a] = stamp_;
        const auto& ae = effects_[a];
        out = ae.always;
        auto fires = [&](const effect_entry& e) {
            for (const auto& c : e.conditions)
                if (!c.holds(v)) return;
            out.push_back(e.target);
        };
        for (auto x : ae.vars) {
            const std::int32_t fact = vars_->fact(x, v[x]);
            auto lo = std::lower_bound(ae.indexed.begin(), ae.indexed.end(), fact,
                                       [](const indexed_effect& e, std::int32_t f) { return e.fact < f; });
            for (; lo != ae.indexed.end() && lo->fact == fact; ++lo) fires(lo->effect);
        }
        for (const auto& e : ae.other) fires(e);
        return out;
    }

    bool successor(const std::int32_t* v, const std::vector<std::int32_t>& step) {
        ++set_round_;
        std::copy(v, v + nx_, next_.begin());
        for (auto a : step)
            for (const auto& t : fired(a, v)) {
                if (set_stamp_[t.var] == set_round_) {
                    if (set_value_[t.var] != t.value) return false;
                    continue;
                }
                set_stamp_[t.var] = set_round_;
                set_value_[t.var] = t.value;
                next_[t.var] = t.value;
            }
        return true;
    }

    const model::ground_problem* g_;
    const model::state_variables* vars_;
    std::int32_t nx_;
    std::vector<clause> clauses_;
    std::vector<std::vector<std::int32_t>> by_fact_, eq_occ_;
    std::vector<std::int32_t> eq_need_, eq_general_, static_residual_;
    std::vector<char> never_;
    std::vector<std::vector<std::int32_t>> groups_of_, exclusive_;
    std::vector<std::int32_t> required_;
    std::vector<int> members_;
    std::vector<std::int32_t> block_rank_, free_actions_, touched_; ///< block order; no "x == v" precondition
    std::vector<std::int32_t> amo_key_, blocks_, block_group_, sorted_;
    std::vector<std::uint32_t> block_begin_;
    std::vector<action_effects> effects_;
    std::vector<std::vector<var_test>> invariants_, at_most_one_, goal_;
    std::vector<std::vector<std::int32_t>> inv_by_fact_;
    std::vector<std::int32_t> inv_general_;
    std::vector<std::vector<std::int32_t>> inv_falsified_by_, inv_of_var_, amo_of_var_;
    std::vector<int> fact_distance_;
    // per-state scratch
    std::uint64_t must_ = 0;
    std::vector<std::int32_t> must_vars_;
    std::vector<std::uint64_t> changes_;
    std::uint64_t stamp_ = 0, set_round_ = 0;
    std::vector<std::uint64_t> clause_stamp_, action_stamp_, forbidden_, fired_stamp_, set_stamp_;
    std::vector<std::int32_t> eq_count_, set_value_, next_, residual_, candidates_, step_;
    std::vector<std::vector<var_test>> fired_;
    std::vector<char> on_;
};

} // namespace hybrid::search::states
