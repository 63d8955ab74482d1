#pragma once
// One generated instance: draws from the seed until one has a feasible plan within
// the largest makespan allowed, sets its horizon to the smallest feasible makespan
// plus the slack, and checks the text it will write with the domain's loader.
#include <chrono>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "horizon.hpp"
#include "instance_json.hpp"
#include "legged.hpp"
#include "legged/domain.hpp"
#include "legged/load.hpp"
#include "legged/planners.hpp" // the planners' engines come compiled (hybrid_legged_planners)
#include "manipulation.hpp"
#include "manipulation/domain.hpp"
#include "manipulation/load.hpp"
#include "manipulation/planners.hpp"

namespace hybrid_gen {

/// The generator will not write the instance asked for (the message says why).
struct refusal : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct options {
    std::uint64_t seed = 1;
    std::string name;              ///< the instance's name
    int slack = 0;                 ///< horizon = smallest feasible makespan + slack
    int max_horizon = 13;          ///< the largest makespan searched
    int attempts = 20;             ///< draws before refusing
    double timeout = 60;           ///< wall seconds for each makespan search
    bool allow_infeasible = false; ///< write the first draw even without a feasible plan
};

struct generated {
    std::string text; ///< the instance file, one line, no newline
    int horizon = 0;
    int min_makespan = -1; ///< -1: no feasible plan within max_horizon (only with allow_infeasible)
    int draws = 0;         ///< draws made, the written one included
    double seconds = 0;
};

/// The planners that decide the makespans, on the state-space search (docs/search.md:
/// with the domains' goal bounds it finds FIRST 10-1000x sooner than the SAT search):
/// L_leg precomputed and L_bal interleaved; both manipulation checks interleaved (few
/// distinct inputs are ever asked).
using legged_planner = hybrid::planner<legged::domain, hybrid::search::state_space, hybrid::Pre<legged::leg_reach>,
                                       hybrid::Interleaved<legged::balance>>;
using manipulation_planner =
    hybrid::planner<manipulation::domain, hybrid::search::state_space, hybrid::Interleaved<manipulation::robots_check>,
                    hybrid::Interleaved<manipulation::payload_check>>;

namespace detail {

/// The file's text, after the loader has read it back to the same instance.
template <class Instance, class Parse> std::string checked_text(const Instance& in, Parse parse) {
    const std::string text = format(to_json(in));
    std::string again;
    try {
        again = format(to_json(parse(nlohmann::json::parse(text), in.name + ".json")));
    } catch (const hybrid::input_error& e) {
        throw std::logic_error(std::string("hybrid-gen made an instance its loader refuses: ") + e.what());
    }
    if (again != text) throw std::logic_error("hybrid-gen: " + in.name + " does not read back as written");
    return text;
}

template <class Planner, class Draw, class Parse> generated generate(const options& o, Draw draw, Parse parse) {
    const auto start = std::chrono::steady_clock::now();
    const auto seconds = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    const auto undecided = [&](const std::string& what, int draw_number) {
        return refusal(o.name + ": " + what + " did not finish within --timeout " + nlohmann::json(o.timeout).dump() +
                       " s (seed " + std::to_string(o.seed) + ", draw " + std::to_string(draw_number) +
                       "); a longer --timeout decides it");
    };
    random rng(o.seed);
    int valid_draws = 0;
    for (int k = 1; k <= o.attempts; ++k) {
        auto in = draw(rng);
        if (!in) continue; // no valid initial state in this draw
        ++valid_draws;
        in->name = o.name;
        const makespan_answer smallest = smallest_feasible_makespan<Planner>(*in, o.max_horizon, o.timeout);
        if (smallest.timed_out) throw undecided("the search for the smallest feasible makespan", k);
        if (smallest.makespan >= 0) {
            in->horizon = smallest.makespan + o.slack;
            const makespan_answer at = o.slack == 0 ? smallest : feasible_at<Planner>(*in, in->horizon, o.timeout);
            if (at.timed_out) throw undecided("the search at makespan " + std::to_string(in->horizon), k);
            if (at.makespan >= 0) return {checked_text(*in, parse), in->horizon, smallest.makespan, k, seconds()};
        }
        if (o.allow_infeasible) {
            if (smallest.makespan < 0) in->horizon = o.max_horizon + o.slack;
            return {checked_text(*in, parse), in->horizon, smallest.makespan, k, seconds()};
        }
    }
    throw refusal(o.name + ": no draw of seed " + std::to_string(o.seed) + " has a feasible plan " +
                  (o.slack ? "at its smallest feasible makespan + " + std::to_string(o.slack) + " " : std::string()) +
                  "within makespan " + std::to_string(o.max_horizon) + " (" + std::to_string(o.attempts) + " draws, " +
                  std::to_string(valid_draws) +
                  " with a valid initial state); try another --seed, a larger --max-horizon or --attempts, "
                  "or --allow-infeasible");
}

} // namespace detail

inline generated generate_legged(const options& o, const legged_params& p) {
    return detail::generate<legged_planner>(
        o, [&](random& rng) { return draw_legged(p, rng); }, &legged::parse_instance);
}

inline generated generate_manipulation(const options& o, const manipulation_params& p) {
    manipulation::instance probe;
    probe.width = p.width, probe.height = p.height;
    place_shoulders(probe);
    if (robots_near_threshold(probe))
        throw refusal(o.name + ": on a " + std::to_string(p.width) + "x" + std::to_string(p.height) +
                      " table some end-effector pair lies within 1e-7 of L_rob's threshold; choose another size");
    return detail::generate<manipulation_planner>(
        o, [&](random& rng) { return draw_manipulation(p, rng); }, &manipulation::parse_instance);
}

} // namespace hybrid_gen
