// hybrid-plan --instance FILE --strategy SPEC --mode first|all [options]
//
// Plans an instance file of the legged or the manipulation domain (its `domain`
// field says which) with a strategy per low-level check and prints one JSON
// object with the statistics of DESIGN.md. Exit codes: 0 the run completed,
// 1 bad input or usage, 3 the time limit stopped the run, 4 the memory limit,
// 130 SIGINT (run_guard.hpp).
#include <charconv>
#include <cmath>
#include <iostream>
#include <new>
#include <set>
#include <string>
#include <string_view>

#include "common/strict_json.hpp"
#include "request.hpp"
#include "run_guard.hpp"

namespace {

using namespace hybrid_plan;

constexpr const char* usage_text = R"(usage: hybrid-plan --instance FILE --strategy SPEC --mode first|all [options]
       hybrid-plan --instance FILE --dump-check NAME

Plans a legged or manipulation instance (the file's "domain" field) with a strategy
per low-level check, and prints one JSON object: the plans' statistics (time_first,
time_all, ll_time, ll_count, infeasible_first, infeasible_all, plans, feasible_pct,
peak_rss_mb, timed_out), per check and search statistics, instance, strategy, mode
and horizon.

  --instance FILE     the instance file (JSON)
  --strategy SPEC     a strategy per check: CHECK=NAME,... or all=NAME, e.g.
                      leg=pre,bal=int (legged: leg, bal; manipulation: rob, pay);
                      checks not named are not checked
                      NAME: none, pre, int, int-la (Interleaved with look-ahead),
                      filt, repl (restart), repl-inc (incremental), repl-batch
  --mode first|all    the first feasible plan, or every one at the makespan
  --max-plans N       the cap of --mode all (default 10000)
  --timeout S         wall seconds for the run (> 0); when reached, the JSON says
                      "timed_out": true and the exit code is 3
  --memory-limit MB   the address space of the process; when exhausted, the partial
                      statistics say "memory_out": true and the exit code is 4
  --incremental MAX   search the smallest makespan in 0..MAX, reported as horizon
                      (default: the instance's horizon)
  --portfolio N       --mode first only: N SAT configurations (restarts, phase, seed)
                      search at once, one thread each; the first answer wins
                      (reported as "portfolio": {"members", "winner"})
  --print-plans       add "plan_list", the feasible plans in canonical form
  --dimacs OUT        write the CNF at the instance's horizon (Pre's constraints
                      included, other checks left out) to OUT, then plan as usual
  --dump-check NAME   print a two-cell check's table as "x0 y0 x1 y1 0|1" lines
                      (legged: leg; manipulation: rob, pay) and exit, no planning
  --render FILE       draw the first plan found: FILE.html, a page stepping through
                      it; FILE.svg, one file per state (FILE-000.svg, FILE-001.svg, ...)
  --explain           print the first plan's history on stderr: each state's atoms,
                      each check's inputs and verdict, each step's actions; without
                      a plan, why: checks failing on S0, a plan without checks or not
  --help              this text

Exit code: 0 the run completed (with plans or without), 1 bad input or usage,
3 the time limit stopped the run, 4 the memory limit, 130 SIGINT (the JSON then
says "interrupted": true). A limit reached inside a check, a precomputation or
the lowering prints the partial statistics ("partial": true).
)";

/// A message naming what is wrong, then exit code 1.
[[noreturn]] void fail(const std::string& what) {
    std::cerr << "hybrid-plan: " << what << "\n(hybrid-plan --help lists the options)\n";
    std::exit(exit_bad_input);
}

template <class T> T parse_number(std::string_view flag, std::string_view text, const char* expected) {
    T x{};
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
    if (ec != std::errc{} || end != text.data() + text.size())
        fail(std::string(flag) + " expects " + expected + ", not '" + std::string(text) + "'");
    return x;
}

request parse_command_line(int argc, char** argv) {
    request r;
    std::set<std::string_view> seen;
    bool has_mode = false;
    for (int i = 1; i < argc; ++i) {
        const std::string_view flag(argv[i]);
        if (flag == "--help") {
            std::cout << usage_text;
            std::exit(exit_completed);
        }
        if (!flag.starts_with("--")) fail("unexpected argument '" + std::string(flag) + "'");
        if (!seen.insert(flag).second) fail(std::string(flag) + " is given twice");
        auto value = [&]() -> std::string_view {
            if (i + 1 >= argc) fail(std::string(flag) + " needs a value");
            return argv[++i];
        };
        if (flag == "--instance") {
            r.instance_path = value();
        } else if (flag == "--strategy") {
            r.strategy = value();
        } else if (flag == "--mode") {
            const std::string_view m = value();
            if (m != "first" && m != "all") fail("--mode expects first or all, not '" + std::string(m) + "'");
            r.options.mode = m == "first" ? hybrid::mode::first : hybrid::mode::all;
            has_mode = true;
        } else if (flag == "--max-plans") {
            r.options.max_plans = parse_number<std::uint64_t>(flag, value(), "a positive integer");
            if (r.options.max_plans == 0) fail("--max-plans expects a positive integer, not 0");
        } else if (flag == "--timeout") {
            const std::string_view text = value();
            r.options.timeout = parse_number<double>(flag, text, "a positive number of seconds");
            if (!(r.options.timeout > 0) || !std::isfinite(r.options.timeout))
                fail("--timeout expects a positive number of seconds, not '" + std::string(text) + "'");
        } else if (flag == "--memory-limit") {
            r.memory_limit_mb = parse_number<std::uint64_t>(flag, value(), "a positive number of megabytes");
            if (r.memory_limit_mb == 0) fail("--memory-limit expects a positive number of megabytes, not 0");
        } else if (flag == "--incremental") {
            r.options.incremental_max = parse_number<int>(flag, value(), "a makespan (a non-negative integer)");
            if (r.options.incremental_max < 0)
                fail("--incremental expects a makespan (a non-negative integer), not " +
                     std::to_string(r.options.incremental_max));
        } else if (flag == "--portfolio") {
            r.portfolio = parse_number<unsigned>(flag, value(), "a number of configurations (>= 1)");
            if (r.portfolio == 0) fail("--portfolio expects a number of configurations (>= 1), not 0");
        } else if (flag == "--print-plans") {
            r.print_plans = true;
        } else if (flag == "--dimacs") {
            r.dimacs_path = value();
        } else if (flag == "--dump-check") {
            r.dump_check = value();
        } else if (flag == "--explain") {
            r.explain = true;
        } else if (flag == "--render") {
            r.render_path = value();
            if (!r.render_path->ends_with(".html") && !r.render_path->ends_with(".svg"))
                fail("--render expects FILE.html or FILE.svg, not '" + *r.render_path + "'");
        } else {
            fail("unknown option '" + std::string(flag) + "'");
        }
    }
    if (r.instance_path.empty()) fail("--instance FILE is required");
    if (!r.dump_check) {
        if (r.strategy.empty()) fail("--strategy SPEC is required (e.g. --strategy all=int)");
        if (!has_mode) fail("--mode first|all is required");
        if (r.portfolio > 1 && r.options.mode != hybrid::mode::first) fail("--portfolio needs --mode first");
    }
    return r;
}

/// The `domain` field of the instance file, checked before its domain's loader runs.
std::string domain_of(const nlohmann::json& file, const std::string& path) {
    if (!file.is_object()) strict_json::fail(path, "(top level)", "expected an object, got " + strict_json::type_of(file));
    const auto it = file.find("domain");
    if (it == file.end()) strict_json::fail(path, "domain", "missing required field");
    const std::string domain = strict_json::to_string(*it, path, "domain");
    if (domain != "legged" && domain != "manipulation")
        strict_json::fail(path, "domain", "expected \"legged\" or \"manipulation\", got \"" + domain + "\"");
    return domain;
}

} // namespace

int main(int argc, char** argv) {
    request r = parse_command_line(argc, argv);
    run_guard& guard = run_guard::instance();
    guard.start(r.options.timeout, r.memory_limit_mb);
    r.options.interrupt = guard.interrupt_flag();
    r.options.on_plan = [&guard](const hybrid::plan&) { guard.plan_found(); };
    try {
        const nlohmann::json file = strict_json::read_file(r.instance_path);
        return domain_of(file, r.instance_path) == "legged" ? run_legged(file, r) : run_manipulation(file, r);
    } catch (const hybrid::input_error& e) {
        std::cerr << "hybrid-plan: " << e.what() << '\n';
    } catch (const hybrid::usage_error& e) {
        std::cerr << "hybrid-plan: " << e.what() << '\n';
    } catch (const hybrid::check_error& e) {
        std::cerr << "hybrid-plan: " << e.what() << '\n';
    } catch (const std::bad_alloc&) {
        if (!guard.claim_report()) guard.wait_for_exit();
        std::cerr << "hybrid-plan: out of memory" << (r.memory_limit_mb ? " (--memory-limit " + std::to_string(r.memory_limit_mb) + " MB)" : "") << '\n';
        guard.report_partial("memory_out", exit_memory_out);
    }
    return exit_bad_input;
}
