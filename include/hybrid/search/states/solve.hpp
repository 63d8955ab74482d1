#pragma once
// A planner's problem and composition solved by the state-space search:
//     hybrid::planner<legged::domain, hybrid::Pre<legged::leg_reach>, hybrid::Interleaved<legged::balance>> p(in);
//     auto result = hybrid::search::states::solve(p, {.mode = hybrid::mode::all});
// It takes what the planner exposes (its instance, ground problem and strategy
// table), so any planner type works without change.
#include "../../error.hpp"
#include "../../strategy/options.hpp"
#include "engine.hpp"
#include "limits.hpp"

namespace hybrid::search::states {

template <class Planner>
solve_result solve(const Planner& planner, const solve_options& opt = {}, search_limits limits = {}) {
    int n = opt.makespan;
    if (n < 0) {
        if constexpr (requires { planner.instance().horizon; })
            n = static_cast<int>(planner.instance().horizon);
        else
            throw usage_error("no makespan: set solve_options::makespan (the instance has no horizon)");
    }
    state_engine<typename Planner::domain> e(planner.instance(), planner.problem(), Planner::strategies(), opt, limits);
    return e.run(n);
}

} // namespace hybrid::search::states
