#pragma once
// The makespans of a drawn instance, by the library's planner: the smallest with
// a feasible plan (incremental horizon), and whether one given makespan has one.
#include <hybrid/plan.hpp>

namespace hybrid_gen {

struct makespan_answer {
    int makespan = -1; ///< the smallest feasible makespan; -1: none within the bound
    bool timed_out = false;
};

/// The smallest makespan in 0..max with a feasible plan, by Planner (FIRST).
template <class Planner, class Instance>
makespan_answer smallest_feasible_makespan(const Instance& in, int max, double timeout) {
    Planner planner(in);
    const auto r = planner.solve({.mode = hybrid::mode::first, .timeout = timeout, .incremental_max = max});
    return {r.plans.empty() ? -1 : r.stats.horizon, r.stats.timed_out};
}

/// Whether makespan n has a feasible plan (makespan -1 in the answer: it has none).
template <class Planner, class Instance> makespan_answer feasible_at(const Instance& in, int n, double timeout) {
    Planner planner(in);
    const auto r = planner.solve({.mode = hybrid::mode::first, .timeout = timeout, .makespan = n});
    return {r.plans.empty() ? -1 : n, r.stats.timed_out};
}

} // namespace hybrid_gen
