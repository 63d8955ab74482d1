// hybrid::solve_portfolio: the fastest member wins and the others stop; the
// caller's interrupt stops all; errors and bad use are reported. First with
// members whose speed the test sets, then with a real planner (the tutorial
// domain), whose answers must be those of the single configuration.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <set>
#include <stdexcept>
#include <thread>

#include <hybrid/portfolio.hpp>

#include "tutorial/fetch.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace race_test {
namespace {

using clock_type = std::chrono::steady_clock;
using namespace std::chrono_literals;

/// A member that "finds a plan" after `ms` milliseconds unless interrupted first.
hybrid::solve_result fake_member(const hybrid::solve_options& o, std::chrono::milliseconds ms) {
    const auto start = clock_type::now();
    hybrid::solve_result r;
    while (clock_type::now() - start < ms) {
        if (o.interrupt && o.interrupt->load()) {
            r.stats.timed_out = true;
            return r;
        }
        std::this_thread::sleep_for(1ms);
    }
    r.plans.emplace_back();
    r.stats.plans = 1;
    if (o.on_plan) o.on_plan(r.plans.back());
    return r;
}

double seconds_since(clock_type::time_point t) { return std::chrono::duration<double>(clock_type::now() - t).count(); }

} // namespace

TEST_CASE("portfolio_configs: the base first, then the restart schedule, the phase and the seed varied") {
    hybrid::sat::config base;
    base.seed = 7;
    const auto c = hybrid::portfolio_configs(4, base);
    REQUIRE(c.size() == 4);
    CHECK(c[0].restarts == base.restarts);
    CHECK(c[0].default_phase == base.default_phase);
    CHECK(c[0].seed == 7);
    std::set<std::pair<int, bool>> kinds;
    std::set<std::uint64_t> seeds;
    for (const auto& x : c) kinds.insert({static_cast<int>(x.restarts), x.default_phase}), seeds.insert(x.seed);
    CHECK(kinds.size() == 4); // every combination of the two restart schedules and the two phases
    CHECK(seeds.size() == 4);
}

TEST_CASE("portfolio: the fastest member wins, the others are stopped, on_plan is called once") {
    std::atomic<int> plans_reported{0}, stopped_early{0};
    hybrid::solve_options opt;
    opt.on_plan = [&](const hybrid::plan&) { ++plans_reported; };
    const auto configs = hybrid::portfolio_configs(3);
    const auto start = clock_type::now();
    const auto raced = hybrid::solve_portfolio(
        [&](const hybrid::solve_options& o) {
            const auto ms = o.sat.seed == 1 ? 30ms : 5000ms; // member 1 is the fast one
            auto r = fake_member(o, ms);
            if (r.stats.timed_out) ++stopped_early;
            return r;
        },
        opt, configs);
    CHECK(seconds_since(start) < 2.5);
    CHECK(raced.winner == 1);
    CHECK(raced.result.stats.plans == 1);
    CHECK_FALSE(raced.result.stats.timed_out);
    CHECK(plans_reported == 1);
    CHECK(stopped_early == 2);
}

TEST_CASE("portfolio: the caller's interrupt stops every member") {
    std::atomic<bool> interrupt{false};
    hybrid::solve_options opt;
    opt.interrupt = &interrupt;
    std::thread stopper([&] {
        std::this_thread::sleep_for(50ms);
        interrupt = true;
    });
    const auto start = clock_type::now();
    const auto raced = hybrid::solve_portfolio([](const hybrid::solve_options& o) { return fake_member(o, 5000ms); },
                                               opt, hybrid::portfolio_configs(2));
    stopper.join();
    CHECK(seconds_since(start) < 2.5);
    CHECK(raced.result.stats.timed_out);
    CHECK(raced.result.stats.plans == 0);
}

TEST_CASE("portfolio: a member's error is the answer only when every member fails") {
    const auto configs = hybrid::portfolio_configs(2);
    const auto raced = hybrid::solve_portfolio(
        [](const hybrid::solve_options& o) {
            if (o.sat.seed == 0) throw std::runtime_error("member 0 failed");
            return fake_member(o, 20ms);
        },
        {}, configs);
    CHECK(raced.winner == 1);
    CHECK_THROWS_WITH(
        hybrid::solve_portfolio(
            [](const hybrid::solve_options&) -> hybrid::solve_result { throw std::runtime_error("no member can"); }, {},
            configs),
        "no member can");
    CHECK_THROWS_AS(hybrid::solve_portfolio([](const auto& o) { return fake_member(o, 1ms); },
                                            {.mode = hybrid::mode::all}, configs),
                    hybrid::usage_error);
    CHECK_THROWS_AS(hybrid::solve_portfolio([](const auto& o) { return fake_member(o, 1ms); }, {}, {}),
                    hybrid::usage_error);
}

TEST_CASE("portfolio: on a planner, the answers of the single configuration, and valid plans") {
    fetch::instance in;
    in.width = 4, in.height = 3;
    in.base = in.cell(0, 1), in.hand = in.cell(1, 1), in.cup = in.cell(2, 1), in.goal = in.cell(3, 1);
    for (int horizon : {2, 7}) { // 2: no plan that short; 7: plans exist
        in.horizon = horizon;
        const hybrid::planner<fetch::domain, hybrid::Interleaved<fetch::arm_reach>> planner(in);
        const auto single = planner.solve({.mode = hybrid::mode::first});
        for (std::size_t n : {2, 4}) {
            const auto raced = hybrid::solve_portfolio([&](const hybrid::solve_options& o) { return planner.solve(o); },
                                                       {.mode = hybrid::mode::first}, hybrid::portfolio_configs(n));
            CHECK(raced.winner < n);
            CHECK_FALSE(raced.result.stats.timed_out);
            CHECK(raced.result.stats.plans == single.stats.plans);
            REQUIRE(raced.result.plans.size() == single.plans.size());
            for (const auto& p : raced.result.plans) CHECK_FALSE(planner.validate(p));
        }
    }
}

} // namespace race_test
