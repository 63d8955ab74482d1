// hybrid-plan --instance FILE --strategy SPEC --mode first|all [options]
//
// Plans an instance file of the legged or the manipulation domain (its `domain`
// field says which) with a strategy per low-level check and prints one JSON
// object with the statistics of DESIGN.md. Exit codes: 0 the run completed,
// 1 bad input or usage, 3 the time limit stopped the run, 4 the memory limit,
// 130 SIGINT (hybrid_tools/cli/run_guard.hpp); 2 an internal error
// (hybrid_tools/cli/errors.hpp). The options and the planning flow are those of
// hybrid::cli::plan_main, which gives the same tool for a user's own domain.
#include <iostream>
#include <string>

#include <hybrid_tools/cli/plan_command_line.hpp>
#include <hybrid_tools/cli/plan_run.hpp>

#include "common/strict_json.hpp"
#include "request.hpp"

namespace {

using namespace hybrid_plan;

constexpr const char* about_text =
    R"(Plans a legged or manipulation instance (the file's "domain" field) with a strategy
per low-level check, and prints one JSON object: the plans' statistics (time_first,
time_all, ll_time, ll_count, infeasible_first, infeasible_all, plans, feasible_pct,
peak_rss_mb, timed_out), per check and search statistics, instance, strategy, mode
and horizon.)";

/// The `domain` field of the instance file, checked before its domain's loader runs.
std::string domain_of(const nlohmann::json& file, const std::string& path) {
    if (!file.is_object())
        strict_json::fail(path, "(top level)", "expected an object, got " + strict_json::type_of(file));
    const auto it = file.find("domain");
    if (it == file.end()) strict_json::fail(path, "domain", "missing required field");
    const std::string domain = strict_json::to_string(*it, path, "domain");
    if (domain != "legged" && domain != "manipulation")
        strict_json::fail(path, "domain", "expected \"legged\" or \"manipulation\", got \"" + domain + "\"");
    return domain;
}

} // namespace

int main(int argc, char** argv) {
    hybrid::cli::plan_help help;
    help.tool = "hybrid-plan";
    help.about = about_text;
    help.checks = "legged: leg, bal; manipulation: rob, pay";
    help.dump_check = help.render = true;
    request r;
    return hybrid::cli::run_planning_tool(help.tool, r, [&](hybrid::cli::run_guard& guard) {
        r = hybrid::cli::parse_plan_command_line(argc, argv, help);
        hybrid::cli::arm(guard, r);
        const nlohmann::json file = strict_json::read_file(r.instance_path);
        return domain_of(file, r.instance_path) == "legged" ? run_legged(file, r) : run_manipulation(file, r);
    });
}
