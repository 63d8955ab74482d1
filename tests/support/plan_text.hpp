#pragma once
// Plans written as canonical text in tests: "toggle(0) move(R);jump(1)".
#include <string>

#include <hybrid/model/plan.hpp>

namespace test_support {

inline hybrid::plan plan_of(const hybrid::model::ground_problem& g, const std::string& text) {
    return hybrid::parse_plan(g, text);
}

} // namespace test_support
