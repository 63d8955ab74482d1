// Plans the tutorial domain with the reach check interleaved in the search,
// prints every feasible plan and the statistics.
#include <iostream>

#include "fetch.hpp"

int main() {
    fetch::instance in;
    in.width = 4, in.height = 3;
    in.base = in.cell(0, 1), in.hand = in.cell(1, 1), in.cup = in.cell(2, 1), in.goal = in.cell(3, 1);
    in.horizon = 7;

    hybrid::planner<fetch::domain, hybrid::Interleaved<fetch::arm_reach>> planner(in);
    auto result = planner.solve({.mode = hybrid::mode::all, .max_plans = 10});
    for (const auto& p : result.plans) std::cout << hybrid::canonical(planner.problem(), p) << '\n';
    const auto& s = result.stats;
    std::cout << "plans " << s.plans << ", checks computed " << s.ll_count << ", time " << s.time_all << " s\n";
    return s.plans > 0 ? 0 : 1;
}
