#pragma once
// Names of planner configurations, derived from their strategy tables:
// the paper's short label ("FILT" when every check has it, "PRE+INT" for one
// strategy per check in check order) and the hybrid-plan SPEC form
// ("leg=pre,bal=int"), which says the same thing in full.
#include <cctype>
#include <string>
#include <vector>

#include "../strategy/table.hpp"
#include "../strategy/spec.hpp"

namespace hybrid::bench {

/// The choice of check k in a strategy table, as strategy/spec.hpp spells it.
inline strategy_choice choice_of(const strategy::strategy_table& t, std::size_t k) {
    return {t.kinds[k], t.kinds[k] == strategy_kind::interleaved && t.lookahead[k] != 0, t.mode};
}

/// "FILT" when all checks share one strategy, else "PRE+INT" (one per check, in order).
inline std::string configuration_label(const strategy::strategy_table& t) {
    auto upper = [](std::string s) {
        for (auto& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        return s;
    };
    std::vector<std::string> names;
    for (std::size_t k = 0; k < t.kinds.size(); ++k) names.push_back(upper(strategy_label(choice_of(t, k))));
    bool uniform = true;
    for (const auto& n : names) uniform = uniform && n == names.front();
    if (names.empty()) return "NONE";
    if (uniform) return names.front();
    std::string out;
    for (const auto& n : names) out += (out.empty() ? "" : "+") + n;
    return out;
}

/// "leg=pre,bal=int": the table as a strategy SPEC over the domain's check names.
inline std::string configuration_spec(const strategy::strategy_table& t, const std::vector<std::string>& check_names) {
    std::string out;
    for (std::size_t k = 0; k < t.kinds.size(); ++k)
        out += (out.empty() ? "" : ",") + check_names[k] + "=" + strategy_label(choice_of(t, k));
    return out;
}

} // namespace hybrid::bench
