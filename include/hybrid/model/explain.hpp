#pragma once
// A plan's history, state by state, as text: each state's true atoms, each
// check's inputs and verdict on it, each step's actions, then the goal. It runs
// the validator's semantics (simulate.hpp, evaluate.hpp) step by step, so that
// a plan the validator refuses is shown up to where it breaks.
#include <algorithm>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "evaluate.hpp"
#include "simulate.hpp"
#include "../detail/gcc_false_positives.hpp"

HYBRID_GCC_FALSE_POSITIVES_OFF

namespace hybrid::model {

namespace detail {

inline void print_state(std::ostream& out, const ground_problem& g, const state& s, std::size_t t) {
    out << 'S' << t << ':';
    for (std::int32_t a = 0; a < g.num_atoms; ++a)
        if (s[a]) out << ' ' << g.atom_names[a];
    out << '\n';
}

/// "base_at()=0,1 hand_at()=1,1": each input as the atom it reads; "!f()" for a false boolean.
inline std::string describe_inputs(const ground_problem& g, const ground_check& c, const std::vector<int>& values) {
    std::string s;
    for (std::size_t i = 0; i < c.inputs.size(); ++i) {
        const auto& in = c.inputs[i];
        if (i) s += ' ';
        if (in.size == 0) {
            s += (values[i] ? "" : "!") + g.atom_names[in.first];
        } else {
            const std::string& first = g.atom_names[in.first];
            s += c.relevant(i, values) ? g.atom_names[in.first + values[i]]
                                       : first.substr(0, first.find('=')) + "=(ignored)";
        }
    }
    return s;
}

} // namespace detail

/// Prints p's history on `out` and returns why p is not a feasible plan
/// (nullopt: it is), with the validator's reasons.
template <class D>
std::optional<std::string> explain_plan(std::ostream& out, const typename D::instance& in, const ground_problem& g,
                                        const plan& p) {
    simulator sim(g);
    std::optional<std::string> broken, failed; // the plan's first structural fault, its first failing check
    auto finish = [&](std::optional<std::string> why) {
        broken = std::move(why);
        auto verdict = broken ? broken : failed;
        out << (verdict ? "infeasible: " + *verdict : std::string("feasible")) << '\n';
        return verdict;
    };
    std::vector<int> values;
    state s = g.initial;
    for (std::size_t t = 0;; ++t) {
        detail::print_state(out, g, s, t);
        if (auto why = sim.refuse_state(s)) {
            out << "  invalid state: " << *why << '\n';
            return finish("S" + std::to_string(t) + ": " + *why);
        }
        for (const auto& c : g.checks) {
            out << "  check " << g.check_names[c.kind] << " (object " << c.object << "): ";
            if (!applies(c, s)) {
                out << "does not apply\n";
                continue;
            }
            read_inputs(c, s, values);
            const bool pass = evaluate_check<D>(in, c.kind, c.object, values);
            out << detail::describe_inputs(g, c, values) << (pass ? " -> passes\n" : " -> FAILS\n");
            if (!pass && !failed)
                failed = "S" + std::to_string(t) + ": check " + g.check_names[c.kind] + " (object " +
                         std::to_string(c.object) + ") fails";
        }
        if (t == p.steps.size()) break;
        const auto& acts = p.steps[t];
        const std::string step = "step " + std::to_string(t) + ": ";
        out << "step " << t << ':';
        if (auto why = refuse_ids(g, acts)) {
            out << " (" << *why << ")\n";
            return finish(step + *why);
        }
        std::vector<std::string> names;
        for (auto a : acts) names.push_back(g.action_names[a]);
        std::sort(names.begin(), names.end());
        for (const auto& n : names) out << ' ' << n;
        out << (acts.empty() ? " (no action: a no-op step)\n" : "\n");
        if (auto why = sim.refuse_step(s, acts)) {
            out << "  invalid step: " << *why << '\n';
            return finish(step + *why);
        }
        auto next = sim.successor(s, acts);
        if (!next) {
            out << "  invalid step: two effects disagree\n";
            return finish(step + "two effects disagree");
        }
        s = std::move(*next);
    }
    const bool goal = sim.goal_holds(s);
    out << "goal: " << (goal ? "holds" : "does not hold") << " in S" << p.steps.size() << '\n';
    return finish(goal ? std::nullopt : std::optional<std::string>("the goal does not hold in the final state"));
}

} // namespace hybrid::model

HYBRID_GCC_FALSE_POSITIVES_ON
