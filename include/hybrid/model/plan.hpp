#pragma once
// A plan: per step, the set of its ground actions (sorted ids). The canonical
// text form (DESIGN.md): steps joined by ';', a step's action names sorted as
// strings and joined by a space; an empty step (a no-op) is empty text between
// two ';'. parse_plan reads it back.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "../error.hpp"
#include "ground.hpp"
#include "../detail/gcc_false_positives.hpp"

HYBRID_GCC_FALSE_POSITIVES_OFF

namespace hybrid {

struct plan {
    std::vector<std::vector<std::int32_t>> steps;
    bool operator==(const plan&) const = default;
};

/// Why a step's action ids are not a set of the problem's actions (an id out of
/// range, or one listed twice), or nullopt. Plans read from elsewhere get this
/// refusal before any id is used as an index.
inline std::optional<std::string> refuse_ids(const model::ground_problem& g, const std::vector<std::int32_t>& acts) {
    for (std::size_t k = 0; k < acts.size(); ++k) {
        if (acts[k] < 0 || acts[k] >= g.num_actions)
            return "action id " + std::to_string(acts[k]) + " does not exist (the problem has " +
                   std::to_string(g.num_actions) + " actions, ids 0.." + std::to_string(g.num_actions - 1) + ")";
        for (std::size_t j = 0; j < k; ++j)
            if (acts[j] == acts[k]) return g.action_names[acts[k]] + " is listed twice in one step";
    }
    return std::nullopt;
}

/// The canonical text of p; throws input_error on an action id that does not exist.
inline std::string canonical(const model::ground_problem& g, const plan& p) {
    std::string out;
    for (std::size_t t = 0; t < p.steps.size(); ++t) {
        if (auto why = refuse_ids(g, p.steps[t])) throw input_error("plan step " + std::to_string(t) + ": " + *why);
        std::vector<std::string> names;
        for (auto a : p.steps[t]) names.push_back(g.action_names[a]);
        std::sort(names.begin(), names.end());
        if (t) out += ';';
        for (std::size_t k = 0; k < names.size(); ++k) out += (k ? " " : "") + names[k];
    }
    return out;
}

/// The plan whose canonical text is `text` (the inverse of canonical): steps
/// separated by ';', a step's action names by spaces, an empty step (a no-op)
/// empty between its separators. "" is the plan of makespan 0; with `makespan`
/// >= 0 the step count must match it, and "" at makespan 1 is one empty step.
/// Throws input_error naming the step and the token that is wrong.
inline plan parse_plan(const model::ground_problem& g, std::string_view text, int makespan = -1) {
    std::unordered_map<std::string_view, std::int32_t> ids;
    for (std::int32_t a = 0; a < g.num_actions; ++a) ids.emplace(g.action_names[a], a);
    plan p;
    if (!text.empty() || makespan == 1)
        for (std::size_t pos = 0;;) {
            const std::size_t end = std::min(text.find(';', pos), text.size());
            const std::string_view step = text.substr(pos, end - pos);
            const std::string where = "plan step " + std::to_string(p.steps.size()) + ": ";
            auto& acts = p.steps.emplace_back();
            for (std::size_t k = 0; k < step.size();) {
                if (step[k] == ' ' || step[k] == '\t') {
                    ++k;
                    continue;
                }
                std::size_t stop = k;
                while (stop < step.size() && step[stop] != ' ' && step[stop] != '\t') ++stop;
                const std::string_view name = step.substr(k, stop - k);
                const auto it = ids.find(name);
                if (it == ids.end()) throw input_error(where + "no action '" + std::string(name) + "' in the problem");
                if (std::find(acts.begin(), acts.end(), it->second) != acts.end())
                    throw input_error(where + "action '" + std::string(name) + "' is listed twice");
                acts.push_back(it->second);
                k = stop;
            }
            std::sort(acts.begin(), acts.end());
            if (end == text.size()) break;
            pos = end + 1;
        }
    if (makespan >= 0 && static_cast<int>(p.steps.size()) != makespan)
        throw input_error("plan: " + std::to_string(p.steps.size()) + " steps, the makespan is " +
                          std::to_string(makespan));
    return p;
}

} // namespace hybrid

HYBRID_GCC_FALSE_POSITIVES_ON
