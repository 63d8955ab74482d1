#pragma once
// The planning flow shared by the domains: the strategy spec picks one of the
// domain's compile-time planners (hybrid::with_planner), which optionally
// writes its CNF, then solves; the result is printed as one JSON object.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <hybrid/diagnose.hpp>
#include <hybrid/dispatch.hpp>
#include <hybrid/model/explain.hpp>
#include <hybrid/plan.hpp>
#include <hybrid/portfolio.hpp>
#include <hybrid_tools/peak_rss.hpp>

#include "json_output.hpp"
#include "render/render.hpp"
#include "request.hpp"
#include "run_guard.hpp"

namespace hybrid_plan {

/// "leg=pre,bal=int": every check named, in the domain's order.
inline std::string normalised_spec(const std::vector<std::string>& checks,
                                   const std::vector<hybrid::strategy_choice>& choices) {
    std::string out;
    for (std::size_t k = 0; k < checks.size(); ++k)
        out += (k ? "," : "") + checks[k] + "=" + hybrid::strategy_label(choices[k]);
    return out;
}

/// Writes to PATH.tmp, then renames it to PATH, so that PATH is never half written.
template <class Planner>
void write_dimacs_file(const Planner& planner, const std::string& path, const hybrid::solve_options& options) {
    const std::string temporary = path + ".tmp";
    {
        std::ofstream out(temporary, std::ios::binary);
        try {
            if (out) planner.write_dimacs(out, options);
        } catch (...) {  // e.g. Pre refused: no CNF, and no temporary left behind
            out.close();
            std::remove(temporary.c_str());
            throw;
        }
        if (!out.flush()) {
            std::remove(temporary.c_str());
            throw hybrid::input_error("--dimacs: cannot write '" + temporary + "'");
        }
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        std::remove(temporary.c_str());
        throw hybrid::input_error("--dimacs: cannot rename '" + temporary + "' to '" + path + "'");
    }
}

template <class D> int plan_instance(const typename D::instance& in, const request& r) {
    const std::vector<std::string> checks = hybrid::check_names<D>();
    const std::vector<hybrid::strategy_choice> choices = [&] {
        try {
            return hybrid::parse_strategy_spec(r.strategy, checks);
        } catch (const hybrid::input_error& e) {
            throw hybrid::input_error(std::string("--strategy: ") + e.what());
        }
    }();
    run_guard& guard = run_guard::instance();
    guard.describe_run(in.name, normalised_spec(checks, choices), r.options.mode == hybrid::mode::first ? "first" : "all");
    return hybrid::with_planner<D>(choices, [&]<class P>(P*) {
        const P planner(in);
        if (r.dimacs_path) write_dimacs_file(planner, *r.dimacs_path, r.options);
        std::size_t winner = 0;
        hybrid::solve_result result;
        if (r.portfolio > 1) {
            auto raced = hybrid::solve_portfolio([&](const hybrid::solve_options& o) { return planner.solve(o); }, r.options,
                                                 hybrid::portfolio_configs(r.portfolio, r.options.sat));
            result = std::move(raced.result), winner = raced.winner;
        } else {
            result = planner.solve(r.options);
        }
        result.stats.peak_rss_mb = hybrid::tools::peak_rss_mb();
        if (r.explain) {
            if (!result.plans.empty()) hybrid::model::explain_plan<D>(std::cerr, in, planner.problem(), result.plans.front());
            else if (!result.stats.timed_out)  // why no plan, at the largest makespan tried
                std::cerr << hybrid::describe(hybrid::diagnose<D>(
                    in, planner.problem(), r.options,
                    r.options.incremental_max >= 0 ? r.options.incremental_max : result.stats.horizon));
        }
        if (r.render_path) {
            if (result.plans.empty()) std::cerr << "hybrid-plan: --render: no feasible plan to draw\n";
            else hybrid::render::write_rendering(*r.render_path, in, planner.problem(), result.plans.front());
        }

        // The statistics name each check's strategy as the spec does (int-la, repl-inc, ...).
        for (auto& c : result.stats.checks)
            for (std::size_t k = 0; k < checks.size(); ++k)
                if (c.name == checks[k]) c.strategy = hybrid::strategy_label(choices[k]);

        const bool incremental = r.options.incremental_max >= 0;
        json_object out;
        out["instance"] = in.name;
        out["strategy"] = normalised_spec(checks, choices);
        out["mode"] = r.options.mode == hybrid::mode::first ? "first" : "all";
        // Incrementally, the horizon is the smallest makespan with a plan: none without one.
        out["horizon"] = incremental && result.stats.plans == 0 ? json_object() : json_object(result.stats.horizon);
        write_statistics(out, result.stats);
        if (r.portfolio > 1) out["portfolio"] = {{"members", r.portfolio}, {"winner", winner}};
        // An interrupt stops the search like the time limit does; the report tells them apart.
        const bool interrupted = guard.interrupted();
        if (interrupted) out["timed_out"] = false;
        out["interrupted"] = interrupted;
        if (r.print_plans) {
            json_object plans = json_object::array();
            for (const auto& p : result.plans) plans.push_back(hybrid::canonical(planner.problem(), p));
            out["plan_list"] = std::move(plans);
        }
        if (!guard.claim_report()) guard.wait_for_exit();
        std::cout << out.dump(2) << '\n';
        return interrupted ? exit_interrupted : result.stats.timed_out ? exit_timed_out : exit_completed;
    });
}

} // namespace hybrid_plan
