#pragma once
// The checks the benchmark-domain tests make on one instance file: ALL gives
// the plan count of expected.json (10 000 when capped), each plan once and
// valid, at the reference horizon; FIRST gives one valid plan.
#include <catch2/catch.hpp>

#include "planning.hpp"

namespace test_support {

template <class D, class Load> void check_all(Load load, const std::string& file, const std::string& spec) {
    CAPTURE(file, spec);
    auto ref = expected(file);
    auto r = run_spec<D>(load(file), spec, {.mode = hybrid::mode::all, .max_plans = 10000});
    CHECK_FALSE(r.stats.timed_out);
    CHECK(r.plans.size() == (ref.at("capped").get<bool>() ? 10000 : ref.at("plans").get<std::uint64_t>()));
    CHECK(r.plan_set().size() == r.plans.size());
    CHECK(r.invalid.empty());
    CHECK(r.stats.horizon == ref.at("horizon").get<int>());
}

template <class D, class Load> void check_first(Load load, const std::string& file, const std::string& spec) {
    CAPTURE(file, spec);
    auto r = run_spec<D>(load(file), spec, {.mode = hybrid::mode::first});
    CHECK(r.plans.size() == 1);
    CHECK(r.invalid.empty());
}

} // namespace test_support
