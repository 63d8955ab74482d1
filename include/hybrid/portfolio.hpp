#pragma once
// A portfolio for FIRST: one problem searched by several SAT configurations at
// once, a thread each; the first to answer wins and the others are stopped
// through solve_options::interrupt. CDCL run times on one formula vary by
// orders of magnitude with the restart schedule, the first phase and the seed,
// so on k cores the portfolio's time is about the fastest member's, not the
// default configuration's. Generic over any `solve(const solve_options&)`
// returning a solve_result, e.g. [&](const auto& o) { return planner.solve(o); }
// (planner::solve is const and builds its own engine, so members share one planner).
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "error.hpp"
#include "sat/config.hpp"
#include "strategy/options.hpp"

namespace hybrid {

/// n configurations that differ where CDCL searches diverge most. The first is
/// `base` itself; then the other restart schedule, the other first phase, both,
/// and so on, each seeded (base.seed + i) so that no two search alike.
inline std::vector<sat::config> portfolio_configs(std::size_t n, const sat::config& base = {}) {
    using sat::restart_policy;
    std::vector<sat::config> out;
    for (std::size_t i = 0; i < n; ++i) {
        sat::config c = base;
        if (i > 0) {
            if (i % 2 == 1)
                c.restarts = base.restarts == restart_policy::luby ? restart_policy::glucose : restart_policy::luby;
            if ((i / 2) % 2 == 1) c.default_phase = !base.default_phase;
            c.seed = base.seed + i;
        }
        out.push_back(c);
    }
    return out;
}

struct portfolio_result {
    solve_result result;    ///< the winner's
    std::size_t winner = 0; ///< its index among the configurations
};

/// Runs solve(options with .sat = configs[i]) for every i on a thread of its own
/// and returns the first answer: the first member to find a plan, or to finish
/// without one (no plan at the makespan, or its own time limit). The caller's
/// interrupt stops every member (the first to stop then answers); on_plan is
/// called for the winner's plan only. If every member throws, the first
/// member's exception is rethrown.
template <class Solve>
portfolio_result solve_portfolio(Solve&& solve, const solve_options& options, const std::vector<sat::config>& configs) {
    if (configs.empty()) throw usage_error("portfolio: no configuration to run");
    if (options.mode != mode::first)
        throw usage_error("portfolio: FIRST only (in ALL every member would enumerate the same plans)");
    if (options.on_refuted) throw usage_error("portfolio: on_refuted is not forwarded from several searches");

    const std::size_t n = configs.size();
    std::atomic<bool> stop{false};
    std::mutex mutex;
    std::condition_variable changed;
    std::optional<std::size_t> winner;
    std::size_t finished = 0;
    std::vector<solve_result> results(n);
    std::vector<std::exception_ptr> errors(n);
    auto claim = [&](std::size_t i) { // under mutex: true if member i is (now) the winner
        if (!winner) {
            winner = i;
            stop.store(true);
        }
        return *winner == i;
    };

    std::vector<std::thread> members;
    members.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
        members.emplace_back([&, i] {
            solve_options o = options;
            o.sat = configs[i];
            o.interrupt = &stop;
            o.on_plan = [&, i](const plan& p) {
                bool mine;
                {
                    const std::lock_guard lock(mutex);
                    mine = claim(i);
                }
                if (mine && options.on_plan) options.on_plan(p);
            };
            try {
                results[i] = solve(o);
            } catch (...) {
                errors[i] = std::current_exception();
            }
            {
                const std::lock_guard lock(mutex);
                ++finished;
                if (!errors[i]) claim(i);
            }
            changed.notify_all();
        });

    {
        std::unique_lock lock(mutex);
        while (!winner && finished < n) {
            changed.wait_for(lock, std::chrono::milliseconds(5));
            if (options.interrupt && options.interrupt->load()) stop.store(true); // the members poll `stop` only
        }
    }
    for (auto& t : members) t.join();
    if (!winner) std::rethrow_exception(errors.front());
    if (errors[*winner]) std::rethrow_exception(errors[*winner]);
    return {std::move(results[*winner]), *winner};
}

} // namespace hybrid
