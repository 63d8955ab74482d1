#pragma once
// The body of the instance-loader fuzz targets: arbitrary bytes parsed as JSON, then
// handed to a domain's strict loader. A hybrid::input_error naming the file is the
// expected answer to bad input; any other exception or a crash is a finding. An
// instance that loads is lowered, and a small one is planned (FIRST, every check
// Interleaved, a short time limit); a plan found must pass the independent validator.
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include <hybrid/plan.hpp>

#include "finding.hpp"

namespace fuzz {

/// Instances up to this many grid cells and this horizon are planned, not only lowered.
inline constexpr int plan_max_cells = 30;
inline constexpr int plan_max_horizon = 5;
/// And those up to this many cells lowered (larger ones are valid but slow to ground).
inline constexpr int lower_max_cells = 400;

template <class Planner, class Parse> int instance_target(const std::uint8_t* data, std::size_t size, Parse parse) {
    const auto j = nlohmann::json::parse(data, data + size, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded()) return 0; // not JSON: read_file's message, not the loader's concern
    typename Planner::instance_type in;
    try {
        in = parse(j, "fuzz.json");
    } catch (const hybrid::input_error& e) {
        require_located(e.what(), "fuzz.json: ");
        return 0;
    }
    const int cells = in.width * in.height;
    if (cells > lower_max_cells) return 0;
    if (cells > plan_max_cells || in.horizon > plan_max_horizon) {
        (void)hybrid::model::lower<typename Planner::domain>(in);
        return 0;
    }
    const Planner planner(in);
    const auto r = planner.solve({.mode = hybrid::mode::first, .timeout = 0.5});
    for (const auto& p : r.plans)
        if (planner.validate(p)) finding("a plan that the validator rejects");
    if (r.plans.empty() && r.stats.plans != 0) finding("a plan counted but not returned");
    return 0;
}

} // namespace fuzz
