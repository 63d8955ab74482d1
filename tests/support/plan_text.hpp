#pragma once
// Plans written as canonical text in tests: "toggle(0) move(R);jump(1)".
#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <string>

#include <hybrid/model/plan.hpp>

namespace test_support {

inline hybrid::plan plan_of(const hybrid::model::ground_problem& g, const std::string& text) {
    hybrid::plan p;
    std::stringstream steps(text);
    for (std::string step; std::getline(steps, step, ';');) {
        p.steps.emplace_back();
        std::stringstream names(step);
        for (std::string name; names >> name;) {
            auto it = std::find(g.action_names.begin(), g.action_names.end(), name);
            if (it == g.action_names.end()) throw std::invalid_argument("no action " + name);
            p.steps.back().push_back(static_cast<std::int32_t>(it - g.action_names.begin()));
        }
        std::sort(p.steps.back().begin(), p.steps.back().end());
    }
    return p;
}

} // namespace test_support
