#pragma once
// A composition described as data: the strategy of each check kind, for tools
// that print, label and group planners (planner::strategies()).
#include <string>
#include <vector>

#include "policies.hpp"

namespace hybrid::strategy {

struct strategy_table {
    std::vector<strategy_kind> kinds; ///< per check kind
    std::vector<char> lookahead;      ///< per check kind: Interleaved with look-ahead
    replan_mode mode = replan_mode::restart;
    std::vector<std::string> names; ///< per check kind: the policy's label
    bool has(strategy_kind k) const {
        for (auto x : kinds)
            if (x == k) return true;
        return false;
    }
};

} // namespace hybrid::strategy
