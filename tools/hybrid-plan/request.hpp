#pragma once
// What main.cpp hands to a domain's entry point: the parsed command line, and
// the exit codes of the tool (DESIGN.md, "Command-line contract").
#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include <hybrid/strategy/options.hpp>

namespace hybrid_plan {

inline constexpr int exit_completed = 0;  ///< the run completed, with plans or without
inline constexpr int exit_bad_input = 1;  ///< bad input or usage (message on stderr)
inline constexpr int exit_timed_out = 3;  ///< the time limit stopped the run (JSON still printed)
inline constexpr int exit_memory_out = 4; ///< --memory-limit stopped the run (partial JSON printed)
inline constexpr int exit_interrupted = 130;  ///< SIGINT stopped the run (JSON printed), as shells count it

struct request {
    std::string instance_path;
    std::string strategy;                     ///< the SPEC text, e.g. "leg=pre,bal=int"
    hybrid::solve_options options;            ///< mode, max_plans, timeout, incremental_max
    bool print_plans = false;
    std::optional<std::string> dimacs_path;   ///< --dimacs OUT
    std::optional<std::string> dump_check;    ///< --dump-check NAME
    std::uint64_t memory_limit_mb = 0;        ///< --memory-limit MB, 0 = none
    std::optional<std::string> render_path;   ///< --render FILE.html|FILE.svg: draw the first plan found
    bool explain = false;                     ///< --explain: the first plan's history on stderr
    unsigned portfolio = 1;                   ///< --portfolio N: N SAT configurations race (hybrid/portfolio.hpp)
};

/// Per-domain entry points, one translation unit each (legged.cpp,
/// manipulation.cpp), so that the two domains' planners compile in parallel.
/// `file` is the instance file's JSON; errors are thrown as hybrid::input_error
/// or hybrid::usage_error. They return the exit code.
int run_legged(const nlohmann::json& file, const request& r);
int run_manipulation(const nlohmann::json& file, const request& r);

} // namespace hybrid_plan
