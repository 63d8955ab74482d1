#pragma once
// A plan: per step, the set of its ground actions (sorted ids). The canonical
// text form (DESIGN.md): steps joined by ';', a step's action names sorted as
// strings and joined by a space.
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "ground.hpp"

namespace hybrid {

struct plan {
    std::vector<std::vector<std::int32_t>> steps;
    bool operator==(const plan&) const = default;
};

inline std::string canonical(const model::ground_problem& g, const plan& p) {
    std::string out;
    for (std::size_t t = 0; t < p.steps.size(); ++t) {
        std::vector<std::string> names;
        for (auto a : p.steps[t]) names.push_back(g.action_names[a]);
        std::sort(names.begin(), names.end());
        if (t) out += ';';
        for (std::size_t k = 0; k < names.size(); ++k) out += (k ? " " : "") + names[k];
    }
    return out;
}

} // namespace hybrid
