#pragma once
// Lowering a ground problem and a makespan to clauses (Kautz & Selman's
// planning as satisfiability, with explanatory frame axioms):
//   state t    — the atoms of S_t, exactly-one per functional fluent (a ladder,
//                or the product encoding on many values: cardinality.hpp),
//                the invariants and the domain's implied clauses;
//   step t     — the actions of step t, their preconditions and step rules,
//                effects into S_{t+1}, and the frame axioms derived from the
//                effects: an atom changes only when an effect that makes the
//                change fires.
// Every auxiliary variable is defined exactly, so a model is fixed by its
// action variables and model counts are plan counts. The formula grows step by
// step (extend_to); the goal is added at a makespan, permanently or under an
// activation literal for the incremental horizon. Given reachability units,
// each state also gets the facts the reachability bounds rule out (implied
// clauses: the same models); given the domain's goal bound as a sum of terms,
// each state gets its sum (goal_terms.hpp), and the goal bounds it.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <map>
#include <span>
#include <vector>

#include "../error.hpp"
#include "../model/ground.hpp"
#include "../model/plan.hpp"
#include "cardinality.hpp"
#include "goal_terms.hpp"
#include "reachability_units.hpp"
#include "../detail/gcc_false_positives.hpp"

HYBRID_GCC_FALSE_POSITIVES_OFF

namespace hybrid::encode {

class encoder {
public:
    /// `bounds`, when given, must be of g and outlive the encoder. An at-most-one over
    /// `product_from` or more literals takes the product encoding, a shorter one the
    /// ladder (cardinality.hpp; ladder_only: the ladder everywhere).
    /// `implied`: add the problem's implied clauses to every state (ground_problem::implied).
    /// `goal_terms`, when given, must be of g and outlive the encoder.
    explicit encoder(const model::ground_problem& g, const reachability_units* bounds = nullptr,
                     std::size_t product_from = product_threshold, bool implied = true,
                     const goal_term_clauses* goal_terms = nullptr)
        : g_(&g), bounds_(bounds), goal_terms_(goal_terms), product_from_(product_from), implied_(implied),
          makes_true_(g.num_atoms), makes_false_(g.num_atoms) {
        in_group_.assign(g.num_atoms, 0);
        for (const auto& grp : g.groups)
            for (int v = 0; v < grp.size; ++v) in_group_[grp.first + v] = 1;
        for (std::size_t e = 0; e < g.effects.size(); ++e) {
            const auto& eff = g.effects[e];
            if (eff.target.negated && in_group_[eff.target.index])
                throw usage_error("effect of " + g.action_names[eff.action] + " makes " +
                                  g.atom_names[eff.target.index] +
                                  " false: a functional fluent changes by getting a new value");
            (eff.target.negated ? makes_false_ : makes_true_)[eff.target.index].push_back(static_cast<std::int32_t>(e));
        }
    }

    const model::ground_problem& problem() const { return *g_; }
    /// Number of steps encoded so far (states 0..steps()).
    int steps() const { return static_cast<int>(action_base_.size()); }

    sat::var state_var(int t, std::int32_t atom) const { return state_base_[t] + atom; }
    sat::var action_var(int t, std::int32_t a) const { return action_base_[t] + a; }
    sat::lit state_lit(int t, model::literal l) const { return sat::lit::make(state_var(t, l.index), l.negated); }

    /// Grows the formula to states 0..n and steps 0..n-1. `expected`: the makespan the
    /// formula will grow to, when larger than n (the sink then makes room for it once).
    template <clause_sink S> void extend_to(S& s, int n, int expected = 0) {
        if (state_base_.empty()) add_state(s, 0);
        while (steps() < n) {
            add_state(s, steps() + 1);
            add_step(s, steps());
            if (steps() == 1) reserve_for(s, std::max(n, expected));
        }
    }

    /// Adds the goal on S_n for good (fixed makespan).
    template <clause_sink S> void add_goal(S& s, int n) {
        extend_to(s, n);
        for (const auto& c : g_->goal) add_state_clause(s, n, c, sat::no_lit);
        add_goal_bounds(s, n, sat::no_lit);
    }

    /// The literal that, assumed, asks for the goal on S_n (incremental horizon).
    template <clause_sink S> sat::lit goal_activation(S& s, int n) {
        extend_to(s, n);
        auto it = activation_.find(n);
        if (it != activation_.end()) return it->second;
        sat::lit act = sat::lit::positive(s.new_var());
        for (const auto& c : g_->goal) add_state_clause(s, n, c, act);
        add_goal_bounds(s, n, act);
        activation_.emplace(n, act);
        return act;
    }

    /// The plan of makespan n in a model (value: var -> bool).
    template <class Value> plan extract(const Value& value, int n) const {
        plan p;
        p.steps.resize(n);
        for (int t = 0; t < n; ++t)
            for (std::int32_t a = 0; a < g_->num_actions; ++a)
                if (value(action_var(t, a))) p.steps[t].push_back(a);
        return p;
    }

    /// A clause that every plan but p satisfies: at some step, an action of p is
    /// missing or another enabled action is there. (A running search blocks its model
    /// by the solver's decision nogood instead, which is shorter.)
    std::vector<sat::lit> blocking_clause(const plan& p) const {
        std::vector<sat::lit> c;
        std::vector<char> in_step(static_cast<std::size_t>(g_->num_actions));
        for (int t = 0; t < static_cast<int>(p.steps.size()); ++t) {
            std::fill(in_step.begin(), in_step.end(), 0);
            for (auto a : p.steps[t]) in_step[static_cast<std::size_t>(a)] = 1;
            for (std::int32_t a = 0; a < g_->num_actions; ++a)
                if (g_->enabled[a])
                    c.push_back(sat::lit::make(action_var(t, a), in_step[static_cast<std::size_t>(a)] != 0));
        }
        return c;
    }

private:
    /// Once state 1 and step 0 are encoded: room in the sink for makespan n, each
    /// further step taking as many variables as the first (an estimate, with an
    /// eighth to spare for what the caller adds per state).
    template <clause_sink S> void reserve_for(S& s, int n) {
        if constexpr (requires(sat::var v) {
                          s.reserve_capacity(v);
                          { s.num_vars() } -> std::convertible_to<sat::var>;
                      }) {
            const std::int64_t per_step = s.num_vars() - state_base_[1];
            const std::int64_t room = (state_base_[1] + per_step * n) * 9 / 8;
            if (room <= std::numeric_limits<sat::var>::max()) s.reserve_capacity(static_cast<sat::var>(room));
        }
    }

    template <clause_sink S> sat::var fresh_block(S& s, std::int32_t n) {
        sat::var first = s.new_var();
        for (std::int32_t k = 1; k < n; ++k) s.new_var();
        return first;
    }

    template <clause_sink S>
    void add_state_clause(S& s, int t, const std::vector<model::literal>& c, sat::lit activation) {
        std::vector<sat::lit> out;
        if (activation != sat::no_lit) out.push_back(~activation);
        for (auto l : c) out.push_back(state_lit(t, l));
        s.add_clause(out);
    }

    sat::lit refuted_lit(int t, const reachability_units::refuted_fact& k) const {
        return sat::lit::make(state_var(t, k.atom), k.atom_value);
    }

    /// S_0..S_n: the facts too far from the goal on S_n are false, and the goal bound's
    /// sum on S_t is at most n - t (under `activation` when given). The facts that cannot
    /// hold yet are fixed by add_state already.
    template <clause_sink S> void add_goal_bounds(S& s, int n, sat::lit activation) {
        if (goal_terms_)
            for (int t = 0; t <= n; ++t) {
                const auto& sum = goal_term_sums_[static_cast<std::size_t>(t)];
                const std::size_t slack = static_cast<std::size_t>(n - t);
                if (slack >= sum.size()) continue;
                if (activation == sat::no_lit)
                    clause(s, {~sum[slack]});
                else
                    clause(s, {~activation, ~sum[slack]});
            }
        if (!bounds_) return;
        for (int t = 0; t <= n; ++t)
            for (const auto& k : bounds_->facts()) {
                if (!bounds_->may_hold(k, t, -1) || bounds_->may_hold(k, t, n)) continue;
                if (activation == sat::no_lit)
                    clause(s, {refuted_lit(t, k)});
                else
                    clause(s, {~activation, refuted_lit(t, k)});
            }
    }

    template <clause_sink S> void add_state(S& s, int t) {
        state_base_.push_back(fresh_block(s, g_->num_atoms));
        std::vector<sat::lit> x;
        if (t == 0) {
            for (std::int32_t a = 0; a < g_->num_atoms; ++a)
                clause(s, {sat::lit::make(state_var(0, a), !g_->initial[a])});
        } else {
            for (const auto& grp : g_->groups) {
                x.clear();
                for (int v = 0; v < grp.size; ++v) x.push_back(sat::lit::positive(state_var(t, grp.first + v)));
                clause(s, {some_of(s, x, true, product_from_)});
            }
        }
        for (const auto& c : g_->invariants) add_state_clause(s, t, c, sat::no_lit);
        if (implied_)
            for (const auto& c : g_->implied) add_state_clause(s, t, c, sat::no_lit);
        if (bounds_ && t > 0)
            for (const auto& k : bounds_->facts())
                if (!bounds_->may_hold(k, t, -1)) clause(s, {refuted_lit(t, k)});
        for (const auto& amo : g_->state_at_most_one) {
            x.clear();
            for (auto l : amo) x.push_back(state_lit(t, l));
            some_of(s, x, true, product_from_);
        }
        if (goal_terms_)
            goal_term_sums_.push_back(goal_terms_->define(s, [&](model::literal l) { return state_lit(t, l); }));
    }

    sat::lit frame_lit(int t, model::literal l) const {
        return l.index >= g_->num_atoms ? sat::lit::make(action_var(t, l.index - g_->num_atoms), l.negated)
                                        : state_lit(t, l);
    }

    // Step t: actions of step t, from S_t to S_{t+1} (both states exist).
    template <clause_sink S> void add_step(S& s, int t) {
        action_base_.push_back(fresh_block(s, g_->num_actions));
        for (std::int32_t a = 0; a < g_->num_actions; ++a)
            if (!g_->enabled[a]) clause(s, {sat::lit::negative(action_var(t, a))});
        std::vector<sat::lit> c;
        for (const auto& pc : g_->step_clauses) {
            c.clear();
            for (auto l : pc) c.push_back(frame_lit(t, l));
            s.add_clause(c);
        }
        // Step rules on action groups.
        std::vector<sat::lit> some(g_->action_groups.size());
        for (std::size_t k = 0; k < g_->action_groups.size(); ++k) {
            const auto& grp = g_->action_groups[k];
            c.clear();
            for (auto a : grp.actions) c.push_back(sat::lit::positive(action_var(t, a)));
            some[k] = some_of(s, c, grp.at_most_one, product_from_);
            if (grp.at_least_one) clause(s, {some[k]});
        }
        for (auto [a, b] : g_->exclusive_groups) clause(s, {~some[a], ~some[b]});
        // Effects, each with its firing literal.
        std::vector<sat::lit> fires(g_->effects.size());
        for (std::size_t e = 0; e < g_->effects.size(); ++e) {
            const auto& eff = g_->effects[e];
            c.assign(1, sat::lit::positive(action_var(t, eff.action)));
            for (auto l : eff.conditions) c.push_back(state_lit(t, l));
            fires[e] = conjunction(s, c, scratch_);
            clause(s, {~fires[e], state_lit(t + 1, eff.target)});
        }
        // Explanatory frame axioms. A functional fluent needs only the positive
        // ones: its exactly-one turns the old value off.
        for (std::int32_t p = 0; p < g_->num_atoms; ++p) {
            sat::lit now = sat::lit::positive(state_var(t, p)), next = sat::lit::positive(state_var(t + 1, p));
            c.assign({now, ~next});
            for (auto e : makes_true_[p]) c.push_back(fires[e]);
            s.add_clause(c);
            if (in_group_[p]) continue;
            c.assign({~now, next});
            for (auto e : makes_false_[p]) c.push_back(fires[e]);
            s.add_clause(c);
        }
    }

    const model::ground_problem* g_;
    const reachability_units* bounds_;
    const goal_term_clauses* goal_terms_;
    std::vector<std::vector<sat::lit>> goal_term_sums_; // per state: "the sum >= j", j = 1..
    std::size_t product_from_;
    bool implied_;
    std::vector<std::vector<std::int32_t>> makes_true_, makes_false_;
    std::vector<char> in_group_;
    std::vector<sat::var> state_base_, action_base_;
    std::map<int, sat::lit> activation_;
    std::vector<sat::lit> scratch_;
};

} // namespace hybrid::encode

HYBRID_GCC_FALSE_POSITIVES_ON
