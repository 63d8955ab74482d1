#pragma once
// What main.cpp hands to a domain's entry point: the parsed command line
// (hybrid_tools/cli/plan_request.hpp) and the instance file's JSON.
#include <nlohmann/json_fwd.hpp>

#include <hybrid_tools/cli/plan_request.hpp>

namespace hybrid_plan {

using request = hybrid::cli::plan_request;
using hybrid::cli::exit_completed;

/// Per-domain entry points, one translation unit each (legged.cpp,
/// manipulation.cpp), so that the two domains' planners compile in parallel.
/// Errors are thrown (hybrid_tools/cli/errors.hpp); they return the exit code.
int run_legged(const nlohmann::json& file, const request& r);
int run_manipulation(const nlohmann::json& file, const request& r);

} // namespace hybrid_plan
