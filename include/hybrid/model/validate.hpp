#pragma once
// The independent plan validator: simulates the plan on the domain's rules
// (simulate.hpp, not the clauses) and evaluates every check on every state.
#include <optional>
#include <string>
#include <vector>

#include "evaluate.hpp"
#include "simulate.hpp"
#include "../detail/gcc_false_positives.hpp"

HYBRID_GCC_FALSE_POSITIVES_OFF

namespace hybrid::model {

/// Why `p` is not a feasible plan (empty optional: it is). With `with_checks`
/// false only the high-level problem is validated (a candidate).
template <class D>
std::optional<std::string> validate(const typename D::instance& in, const ground_problem& g, const plan& p,
                                    bool with_checks = true) {
    simulator sim(g);
    std::vector<state> history;
    if (auto why = sim.run(p, history)) return why;
    if (!with_checks) return std::nullopt;
    std::vector<int> values;
    for (std::size_t t = 0; t < history.size(); ++t)
        for (const auto& c : g.checks) {
            if (!applies(c, history[t])) continue;
            read_inputs(c, history[t], values);
            if (!evaluate_check<D>(in, c.kind, c.object, values))
                return "S" + std::to_string(t) + ": check " + g.check_names[c.kind] + " (object " +
                       std::to_string(c.object) + ") fails";
        }
    return std::nullopt;
}

} // namespace hybrid::model

HYBRID_GCC_FALSE_POSITIVES_ON
