#pragma once
// A composition described as data: the strategy of each check kind, for tools
// that print, label and group planners (planner::strategies()).
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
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
    /// Per check kind: whether every state the search keeps passes it (Pre, Interleaved),
    /// what a domain's goal bound may rely on (model/domain.hpp, enforced_checks).
    std::vector<bool> enforced() const {
        std::vector<bool> out;
        for (auto k : kinds) out.push_back(k == strategy_kind::pre || k == strategy_kind::interleaved);
        return out;
    }
};

/// The table of one strategy choice per check kind, each labelled by names[k] (no
/// labels when names is empty).
inline strategy_table table_of(std::span<const strategy_choice> choices, std::span<const std::string_view> names = {}) {
    strategy_table t;
    for (std::size_t k = 0; k < choices.size(); ++k) {
        t.kinds.push_back(choices[k].kind);
        t.lookahead.push_back(choices[k].lookahead);
        if (choices[k].kind == strategy_kind::replan) t.mode = choices[k].mode;
        if (!names.empty()) t.names.emplace_back(names[k]);
    }
    return t;
}

} // namespace hybrid::strategy
