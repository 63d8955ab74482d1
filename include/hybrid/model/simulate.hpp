#pragma once
// The domain's transition system, executed directly on the ground problem's
// rules — no clauses involved. It is the semantics the encoder must agree with:
// the plan validator and the breadth-first enumerator of the tests run on it.
#include <algorithm>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ground.hpp"
#include "plan.hpp"
#include "../detail/gcc_false_positives.hpp"

HYBRID_GCC_FALSE_POSITIVES_OFF

namespace hybrid::model {

using state = std::vector<bool>;

/// Whether clause c (over state atoms) holds in s.
inline bool clause_holds(const std::vector<literal>& c, const state& s) {
    return std::any_of(c.begin(), c.end(), [&](literal l) { return s[l.index] != l.negated; });
}

class simulator {
public:
    /// Indexes the rules by what they need to be tested: a clause with a literal !x holds
    /// wherever x is false, so it is tested only in the steps with action x (step
    /// clauses) or the states with x true (invariants), by its first such literal; an
    /// effect only in the steps with its action. The first failing rule reported is the
    /// first in the problem's order, as a scan of every rule would find it.
    explicit simulator(const ground_problem& g)
        : g_(&g), step_clauses_of_(g.num_actions), effects_of_(g.num_actions), invariants_of_(g.num_atoms) {
        for (std::size_t k = 0; k < g.step_clauses.size(); ++k) {
            const auto& c = g.step_clauses[k];
            auto guard = std::find_if(c.begin(), c.end(), [&](literal l) { return l.negated && g.is_action(l); });
            (guard == c.end() ? unguarded_steps_ : step_clauses_of_[guard->index - g.num_atoms]).push_back(k);
        }
        for (std::size_t e = 0; e < g.effects.size(); ++e) effects_of_[g.effects[e].action].push_back(e);
        for (std::size_t k = 0; k < g.invariants.size(); ++k) {
            const auto& c = g.invariants[k];
            auto guard = std::find_if(c.begin(), c.end(), [](literal l) { return l.negated; });
            (guard == c.end() ? unguarded_invariants_ : invariants_of_[guard->index]).push_back(k);
        }
    }

    /// Why the action set cannot be a step in `s` (empty optional: it can).
    /// An empty set is a step like any other, a no-op, when the step rules
    /// allow it (they do unless they ask for at least one action).
    std::optional<std::string> refuse_step(const state& s, const std::vector<std::int32_t>& acts) const {
        if (auto why = refuse_ids(*g_, acts)) return why;
        std::vector<char> on(g_->num_actions, 0);
        for (auto a : acts) {
            if (!g_->enabled[a]) return g_->action_names[a] + " is never applicable";
            on[a] = 1;
        }
        auto holds = [&](literal l) {
            bool v = g_->is_action(l) ? on[l.index - g_->num_atoms] : s[l.index];
            return v != l.negated;
        };
        const auto failing =
            first_failing(g_->step_clauses, unguarded_steps_, step_clauses_of_, on,
                          [&](const std::vector<literal>& c) { return std::any_of(c.begin(), c.end(), holds); });
        if (failing < g_->step_clauses.size())
            return "a precondition or step rule fails: " + describe(g_->step_clauses[failing]);
        std::vector<int> members(g_->action_groups.size(), 0);
        for (std::size_t k = 0; k < g_->action_groups.size(); ++k) {
            for (auto a : g_->action_groups[k].actions) members[k] += on[a];
            if (g_->action_groups[k].at_most_one && members[k] > 1)
                return std::string("two actions of one at-most-one group");
            if (g_->action_groups[k].at_least_one && members[k] == 0)
                return std::string(acts.empty() ? "the step has no action, and the step rules ask for at least one"
                                                : "no action of a required group");
        }
        for (auto [a, b] : g_->exclusive_groups)
            if (members[a] && members[b]) return std::string("actions of two exclusive groups share the step");
        return std::nullopt;
    }

    /// S_{t+1} from S_t and a valid step; nullopt when two effects disagree.
    std::optional<state> successor(const state& s, const std::vector<std::int32_t>& acts) const {
        std::vector<char> on(g_->num_actions, 0);
        for (auto a : acts)
            if (a >= 0 && a < g_->num_actions) on[a] = 1;
        std::vector<signed char> set(g_->num_atoms, -1);
        for (std::int32_t a = 0; a < g_->num_actions; ++a) { // the outcome is the same in any order
            if (!on[a]) continue;
            for (auto k : effects_of_[a]) {
                const auto& e = g_->effects[k];
                bool fire = true;
                for (literal c : e.conditions) fire = fire && (s[c.index] != c.negated);
                if (!fire) continue;
                signed char v = e.target.negated ? 0 : 1;
                if (set[e.target.index] != -1 && set[e.target.index] != v) return std::nullopt;
                set[e.target.index] = v;
            }
        }
        state next = s;
        // A new value of a functional fluent replaces the old one.
        for (const auto& grp : g_->groups) {
            int chosen = -1;
            for (int v = 0; v < grp.size; ++v)
                if (set[grp.first + v] == 1) {
                    if (chosen != -1) return std::nullopt;
                    chosen = v;
                }
            if (chosen != -1)
                for (int v = 0; v < grp.size; ++v) next[grp.first + v] = (v == chosen);
        }
        for (std::int32_t a = 0; a < g_->num_atoms; ++a)
            if (set[a] == 0)
                next[a] = false;
            else if (set[a] == 1)
                next[a] = true;
        return next;
    }

    /// Why the state breaks an invariant (empty optional: it does not).
    std::optional<std::string> refuse_state(const state& s) const {
        for (const auto& grp : g_->groups) {
            int n = 0;
            for (int v = 0; v < grp.size; ++v) n += s[grp.first + v];
            if (n != 1) return "a functional fluent has " + std::to_string(n) + " values";
        }
        const auto failing = first_failing(g_->invariants, unguarded_invariants_, invariants_of_, s,
                                           [&](const std::vector<literal>& c) { return clause_holds(c, s); });
        if (failing < g_->invariants.size()) return "an invariant fails: " + describe(g_->invariants[failing]);
        for (const auto& amo : g_->state_at_most_one) {
            int n = 0;
            for (literal l : amo) n += (s[l.index] != l.negated);
            if (n > 1) return "an at-most-one invariant fails";
        }
        return std::nullopt;
    }

    bool goal_holds(const state& s) const {
        return std::all_of(g_->goal.begin(), g_->goal.end(), [&](const auto& c) { return clause_holds(c, s); });
    }

    /// The history S_0..S_n of a plan, or why it is not a valid plan of the
    /// high-level problem (checks not included).
    std::optional<std::string> run(const plan& p, std::vector<state>& history) const {
        history.assign(1, g_->initial);
        if (auto why = refuse_state(history[0])) return "S0: " + *why;
        for (std::size_t t = 0; t < p.steps.size(); ++t) {
            if (auto why = refuse_step(history.back(), p.steps[t])) return "step " + std::to_string(t) + ": " + *why;
            auto next = successor(history.back(), p.steps[t]);
            if (!next) return "step " + std::to_string(t) + ": two effects disagree";
            if (auto why = refuse_state(*next)) return "S" + std::to_string(t + 1) + ": " + *why;
            history.push_back(std::move(*next));
        }
        if (!goal_holds(history.back())) return std::string("the goal does not hold in the final state");
        return std::nullopt;
    }

    std::string describe(const std::vector<literal>& c) const {
        std::string s;
        for (literal l : c) {
            if (!s.empty()) s += " | ";
            s += (l.negated ? "!" : "") +
                 (g_->is_action(l) ? g_->action_names[l.index - g_->num_atoms] : g_->atom_names[l.index]);
        }
        return s;
    }

    const ground_problem& problem() const { return *g_; }

private:
    /// The index of the first clause of `clauses` that fails (clauses.size(): none),
    /// testing only the unguarded ones and those guarded by an element set in `on`:
    /// the one a scan of every clause in order would report.
    template <class On, class Holds>
    static std::size_t
    first_failing(const std::vector<std::vector<literal>>& clauses, const std::vector<std::size_t>& unguarded,
                  const std::vector<std::vector<std::size_t>>& guarded_by, const On& on, Holds holds) {
        std::size_t failing = clauses.size();
        auto test = [&](const std::vector<std::size_t>& ks) {
            for (auto k : ks)
                if (k < failing && !holds(clauses[k])) failing = k;
        };
        test(unguarded);
        for (std::size_t x = 0; x < guarded_by.size(); ++x)
            if (on[x]) test(guarded_by[x]);
        return failing;
    }

    const ground_problem* g_;
    std::vector<std::size_t> unguarded_steps_, unguarded_invariants_;
    std::vector<std::vector<std::size_t>> step_clauses_of_, effects_of_, invariants_of_;
};

} // namespace hybrid::model

HYBRID_GCC_FALSE_POSITIVES_ON
