#pragma once
// The admissible distance of a state to the goal: the largest of its
// variables' projection distances (model/reachability.hpp). A state at depth t
// of a search at makespan n is dropped when t + distance > n.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "../../model/reachability.hpp"
#include "../../model/state_variables.hpp"

namespace hybrid::search::states {

class goal_distance {
public:
    goal_distance(const model::state_variables& vars, const model::reachability& r) {
        for (std::int32_t x = 0; x < vars.size(); ++x) {
            std::vector<int> d(vars.domain(x));
            bool informative = false;
            for (std::int32_t v = 0; v < vars.domain(x); ++v) {
                d[v] = r.to_goal[vars.fact(x, v)];
                informative = informative || d[v] != 0;
            }
            if (!informative) continue;
            vars_.push_back(x);
            table_.push_back(std::move(d));
        }
    }

    /// A lower bound on the steps from v to a goal state (model::unreachable: none).
    int operator()(const std::int32_t* v) const {
        int h = 0;
        for (std::size_t k = 0; k < vars_.size(); ++k) h = std::max(h, table_[k][v[vars_[k]]]);
        return h;
    }

private:
    std::vector<std::int32_t> vars_;
    std::vector<std::vector<int>> table_;
};

} // namespace hybrid::search::states
