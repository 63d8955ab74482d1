#pragma once
// Reachability bounds over the ground problem, valid for every plan of the
// exact semantics (they relax it, never tighten it):
//   earliest(x = v)  the first step at which the fact can hold: a relaxed
//                    planning graph from S0 (h_max style), where an action is
//                    possible once each of its own preconditions (step clauses
//                    whose only action literal is "not this action") has some
//                    literal possible, and an effect fires once its action and
//                    each of its conditions are possible;
//   to_goal(x = v)   the fewest steps from a state where the fact holds to a
//                    state satisfying the goal clauses over x alone: the
//                    distance in x's projection (its domain transition graph,
//                    with every literal on another variable relaxed to true).
//                    One step changes a variable once, so this is admissible.
// An atom can therefore hold in S_t of a plan of makespan n only when
// earliest <= t and t + to_goal <= n: units the SAT encoding may add, and the
// bound by which the state-space search drops states (search/states/bounds.hpp).
#include <algorithm>
#include <climits>
#include <cstdint>
#include <deque>
#include <utility>
#include <vector>

#include "ground.hpp"
#include "state_variables.hpp"

namespace hybrid::model {

inline constexpr int unreachable = INT_MAX;

struct reachability {
    std::vector<int> earliest; ///< per fact of state_variables
    std::vector<int> to_goal;  ///< per fact of state_variables

    /// Whether fact f can hold in S_t of a plan of makespan n.
    bool may_hold(std::int32_t f, int t, int n) const {
        return earliest[f] <= t && to_goal[f] != unreachable && t + to_goal[f] <= n;
    }
};

namespace detail {
/// Per action, its own preconditions: step clauses over the state and "not a" only.
inline std::vector<std::vector<std::vector<var_test>>> own_preconditions(const ground_problem& g,
                                                                         const state_variables& vars) {
    std::vector<std::vector<std::vector<var_test>>> pre(g.num_actions);
    for (const auto& c : g.step_clauses) {
        std::int32_t self = -1, actions = 0;
        for (literal l : c)
            if (g.is_action(l)) {
                ++actions;
                if (l.negated) self = l.index - g.num_atoms;
            }
        if (actions != 1 || self < 0) continue;
        std::vector<var_test> tests;
        for (literal l : c)
            if (!g.is_action(l)) tests.push_back(vars.test(l));
        pre[self].push_back(std::move(tests));
    }
    return pre;
}
} // namespace detail

inline reachability analyse_reachability(const ground_problem& g) {
    const state_variables vars(g);
    const auto pre = detail::own_preconditions(g, vars);
    const std::int32_t nx = vars.size();
    reachability r;
    r.earliest.assign(vars.num_facts(), unreachable);
    r.to_goal.assign(vars.num_facts(), unreachable);

    // Forward: levels of the relaxed planning graph.
    const auto init = vars.values(g.initial);
    for (std::int32_t x = 0; x < nx; ++x) r.earliest[vars.fact(x, init[x])] = 0;
    auto possible = [&](const var_test& t, int level) {
        if (t.eq) return r.earliest[vars.fact(t.var, t.value)] <= level;
        for (std::int32_t v = 0; v < vars.domain(t.var); ++v)
            if (v != t.value && r.earliest[vars.fact(t.var, v)] <= level) return true;
        return false;
    };
    std::vector<std::vector<std::int32_t>> effects_of(g.num_actions);
    for (std::size_t e = 0; e < g.effects.size(); ++e)
        effects_of[g.effects[e].action].push_back(static_cast<std::int32_t>(e));
    // An action is looked at again only in a level where a variable it reads (in its
    // own preconditions or its effects' conditions) gained a value, since only then
    // can its verdict change: each level costs the actions it touches, not all of them.
    std::vector<std::vector<std::int32_t>> readers(nx);
    {
        std::vector<std::int32_t> read;
        for (std::int32_t a = 0; a < g.num_actions; ++a) {
            read.clear();
            for (const auto& c : pre[a])
                for (const auto& t : c) read.push_back(t.var);
            for (auto e : effects_of[a])
                for (literal l : g.effects[e].conditions) read.push_back(vars.test(l).var);
            std::sort(read.begin(), read.end());
            read.erase(std::unique(read.begin(), read.end()), read.end());
            for (auto x : read) readers[x].push_back(a);
        }
    }
    std::vector<char> applicable(g.num_actions, 0), fired(g.effects.size(), 0), queued(g.num_actions, 1);
    std::vector<std::int32_t> todo(g.num_actions); // level 0 looks at every action
    for (std::int32_t a = 0; a < g.num_actions; ++a) todo[a] = a;
    std::vector<std::pair<std::int32_t, std::int32_t>> fresh; // (variable, fact) first reached next level
    for (int level = 0; !todo.empty(); ++level) {
        fresh.clear();
        for (auto a : todo) {
            queued[a] = 0;
            if (!g.enabled[a] || effects_of[a].empty()) continue;
            if (!applicable[a]) {
                bool ok = true;
                for (const auto& c : pre[a]) {
                    bool any = false;
                    for (const auto& t : c) any = any || possible(t, level);
                    if (!(ok = any)) break;
                }
                if (!ok) continue;
                applicable[a] = 1;
            }
            for (auto e : effects_of[a]) {
                if (fired[e]) continue;
                const auto& eff = g.effects[e];
                bool fires = true;
                for (literal l : eff.conditions) fires = fires && possible(vars.test(l), level);
                if (!fires) continue;
                fired[e] = 1; // its conditions stay possible: nothing new later
                auto t = vars.test(eff.target);
                if (!t.eq) continue; // a group atom made false is refused by the encoder
                std::int32_t f = vars.fact(t.var, t.value);
                if (r.earliest[f] == unreachable) fresh.emplace_back(t.var, f);
            }
        }
        todo.clear();
        for (auto [x, f] : fresh) {
            if (r.earliest[f] != unreachable) continue; // reached twice in this level
            r.earliest[f] = level + 1;
            for (auto a : readers[x])
                if (!queued[a]) {
                    queued[a] = 1;
                    todo.push_back(a);
                }
        }
    }

    // Backward: per variable, the distance to its goal values in its projection.
    std::vector<std::vector<char>> goal_ok(nx);
    for (std::int32_t x = 0; x < nx; ++x) goal_ok[x].assign(vars.domain(x), 1);
    for (const auto& c : g.goal) {
        std::int32_t x = -1;
        bool single = !c.empty();
        for (literal l : c) {
            auto t = vars.test(l);
            if (x >= 0 && t.var != x) single = false;
            x = t.var;
        }
        if (!single) continue;
        for (std::int32_t v = 0; v < vars.domain(x); ++v) {
            bool sat = false;
            for (literal l : c) {
                auto t = vars.test(l);
                sat = sat || ((v == t.value) == t.eq);
            }
            if (!sat) goal_ok[x][v] = 0;
        }
    }
    // Edges u -> v of x's projection, stored reversed for the backward search. An
    // effect that no clause over x alone restricts reaches its value from every other
    // value: a flag (from_any) instead of the whole domain as a list.
    std::vector<std::vector<std::vector<std::int32_t>>> into(nx);
    std::vector<std::vector<char>> from_any(nx);
    for (std::int32_t x = 0; x < nx; ++x) {
        into[x].resize(vars.domain(x));
        from_any[x].assign(vars.domain(x), 0);
    }
    std::vector<char> allowed, satisfied;
    for (const auto& eff : g.effects) {
        if (!g.enabled[eff.action]) continue;
        auto t = vars.test(eff.target);
        if (!t.eq) continue;
        const std::int32_t x = t.var, domain = vars.domain(x);
        bool restricted = false;
        // allowed &= the values of x that satisfy the clause, when it is over x alone.
        auto restrict_by = [&](const std::vector<var_test>& clause) {
            int negative = -1; // the one value a negative test excludes; -2: two different ones
            for (const auto& c : clause) {
                if (c.var != x) return; // a literal on another variable may hold: relaxed
                if (!c.eq) negative = negative == -1 || negative == c.value ? c.value : -2;
            }
            if (negative == -2) return; // x != a or x != b: every value satisfies it
            if (!restricted) allowed.assign(domain, 1);
            restricted = true;
            satisfied.assign(domain, negative >= 0 ? 1 : 0);
            if (negative >= 0) satisfied[negative] = 0;
            for (const auto& c : clause)
                if (c.eq) satisfied[c.value] = 1;
            for (std::int32_t u = 0; u < domain; ++u) allowed[u] &= satisfied[u]; // 0/1 bytes: vectorised
        };
        for (const auto& c : pre[eff.action]) restrict_by(c);
        for (literal l : eff.conditions) restrict_by({vars.test(l)});
        if (!restricted) {
            from_any[x][t.value] = 1;
            continue;
        }
        for (std::int32_t u = 0; u < domain; ++u)
            if (allowed[u] && u != t.value) into[x][t.value].push_back(u);
    }
    for (std::int32_t x = 0; x < nx; ++x) {
        auto& in = into[x];
        std::deque<std::int32_t> queue;
        for (std::int32_t v = 0; v < vars.domain(x); ++v)
            if (goal_ok[x][v]) {
                r.to_goal[vars.fact(x, v)] = 0;
                queue.push_back(v);
            }
        bool all_reached = false; // once a value is reached from any other, all are
        auto reach = [&](std::int32_t u, int d) {
            std::int32_t f = vars.fact(x, u);
            if (r.to_goal[f] != unreachable) return;
            r.to_goal[f] = d;
            queue.push_back(u);
        };
        while (!queue.empty()) {
            std::int32_t v = queue.front();
            queue.pop_front();
            const int d = r.to_goal[vars.fact(x, v)] + 1;
            if (from_any[x][v] && !all_reached) {
                all_reached = true;
                for (std::int32_t u = 0; u < vars.domain(x); ++u) reach(u, d);
            }
            for (auto u : in[v]) reach(u, d);
        }
    }
    return r;
}

} // namespace hybrid::model
