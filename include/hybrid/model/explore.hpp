#pragma once
// Breadth-first exploration of the transition system, layer by layer with a
// count per state: the brute-force plan count that the SAT enumeration is
// tested against. Only for small instances.
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "simulate.hpp"

namespace hybrid::model {

/// Every valid step (action set, the empty one included) from state s, in increasing id
/// order. The caller's simulator, built once for the whole exploration (it indexes the rules).
inline std::vector<std::vector<std::int32_t>> valid_steps(const simulator& sim, const state& s) {
    const ground_problem& g = sim.problem();
    // Actions whose own preconditions (clauses over the state and this action only) hold.
    std::vector<char> possible(g.num_actions, 1);
    for (std::int32_t a = 0; a < g.num_actions; ++a) possible[a] = g.enabled[a];
    for (const auto& c : g.step_clauses) {
        std::int32_t self = -1;
        bool only_state = true, sat = false;
        for (literal l : c) {
            if (g.is_action(l)) {
                if (l.negated && self == -1)
                    self = l.index - g.num_atoms;
                else
                    only_state = false;
            } else if (s[l.index] != l.negated) {
                sat = true;
            }
        }
        if (self != -1 && only_state && !sat) possible[self] = 0;
    }
    std::vector<std::int32_t> cand;
    for (std::int32_t a = 0; a < g.num_actions; ++a)
        if (possible[a]) cand.push_back(a);
    std::vector<std::vector<std::int32_t>> amo_of(g.num_actions);
    for (std::size_t k = 0; k < g.action_groups.size(); ++k)
        if (g.action_groups[k].at_most_one)
            for (auto a : g.action_groups[k].actions) amo_of[a].push_back(static_cast<std::int32_t>(k));
    std::vector<int> used(g.action_groups.size(), 0);
    std::vector<std::vector<std::int32_t>> out;
    std::vector<std::int32_t> cur;
    std::function<void(std::size_t)> rec = [&](std::size_t i) {
        if (i == cand.size()) {
            if (!sim.refuse_step(s, cur) && sim.successor(s, cur)) out.push_back(cur);
            return;
        }
        rec(i + 1);
        std::int32_t a = cand[i];
        for (auto k : amo_of[a])
            if (used[k]) return;
        for (auto k : amo_of[a]) used[k] = 1;
        cur.push_back(a);
        rec(i + 1);
        cur.pop_back();
        for (auto k : amo_of[a]) used[k] = 0;
    };
    rec(0);
    return out;
}

/// Number of plans of makespan n whose states all pass `keep` (and the
/// invariants) and whose last state satisfies the goal.
inline std::uint64_t count_plans(
    const ground_problem& g, int n, const std::function<bool(const state&)>& keep = [](const state&) { return true; }) {
    simulator sim(g);
    std::map<state, std::uint64_t> layer;
    if (!sim.refuse_state(g.initial) && keep(g.initial)) layer[g.initial] = 1;
    for (int t = 0; t < n; ++t) {
        std::map<state, std::uint64_t> next;
        for (const auto& [s, ways] : layer)
            for (const auto& step : valid_steps(sim, s)) {
                auto s2 = sim.successor(s, step);
                if (!s2 || sim.refuse_state(*s2) || !keep(*s2)) continue;
                next[*s2] += ways;
            }
        layer = std::move(next);
    }
    std::uint64_t total = 0;
    for (const auto& [s, ways] : layer)
        if (sim.goal_holds(s)) total += ways;
    return total;
}

/// The first implied clause (ground_problem::implied) that a state reachable within
/// `steps` steps breaks, with that state's distance: what the domain's `implied` hook
/// claims, tested by brute force (every valid state, checks not applied, as they only
/// remove states). Empty: the clauses hold wherever `steps` steps reach. Only for small
/// instances.
inline std::optional<std::string> broken_implied(const ground_problem& g, int steps) {
    simulator sim(g);
    auto broken = [&](const state& s) -> const std::vector<literal>* {
        for (const auto& c : g.implied)
            if (!clause_holds(c, s)) return &c;
        return nullptr;
    };
    std::set<state> seen;
    std::vector<state> layer;
    if (!sim.refuse_state(g.initial)) {
        seen.insert(g.initial);
        layer.push_back(g.initial);
    }
    for (int t = 0; !layer.empty(); ++t) {
        for (const auto& s : layer)
            if (const auto* c = broken(s))
                return "the implied clause " + sim.describe(*c) + " fails in a state " + std::to_string(t) +
                       " steps from S0";
        if (t == steps) break;
        std::vector<state> next;
        for (const auto& s : layer)
            for (const auto& step : valid_steps(sim, s)) {
                auto s2 = sim.successor(s, step);
                if (s2 && !sim.refuse_state(*s2) && seen.insert(*s2).second) next.push_back(std::move(*s2));
            }
        layer = std::move(next);
    }
    return std::nullopt;
}

} // namespace hybrid::model
