#pragma once
// The four ways to bring a low-level check into planning (Schüller, Patoglu,
// Erdem, "Levels of Integration between Low-Level Reasoning and Task
// Planning"), as policy types given to the planner:
//     hybrid::planner<legged::domain, hybrid::Pre<legged::leg_reach>, hybrid::Interleaved<legged::balance>>
// A check given no policy is not checked.
//
// A policy is a host-class policy in Loki's sense: the planner's engine (the
// host, strategy/engine.hpp) calls the hooks the policy has and compiles the
// others away. A policy names its check and its statistics label, and has any
// of three hooks, each given a context bound to its check (strategy/context.hpp):
//
//   template <class Ctx> void prepare(Ctx& ctx);
//       once, before the first formula is built: e.g. ctx.forbid_failing_inputs()
//       evaluates the whole input space and forbids the failures in every state.
//   template <class Ctx> void interleave(Ctx& ctx);
//       once per formula: ctx.watch(lookahead) puts the check into the SAT search.
//       A composition where no policy has this hook has no check propagator.
//   template <class Ctx> verdict on_candidate(Ctx& ctx);
//       on every total assignment (a candidate plan) the search finds; ctx.holds()
//       and ctx.forbid_failures() evaluate the check on the candidate's history.
//       A composition where no policy has this hook has no post-check.
//
// The policies are held as members of the engine, so a hook may keep state
// across candidates (see examples/policies/ for a policy written outside the
// library).
#include <cstdint>
#include <string_view>

#include "../model/check.hpp"

namespace hybrid {

enum class strategy_kind : std::uint8_t { none, pre, interleaved, filter, replan };

/// Whether Interleaved also evaluates a check whose inputs are all assigned but one.
enum class lookahead : std::uint8_t {
    off,         ///< only once every input is assigned
    on,          ///< also with one input open: its failing values are ruled out
    as_declared, ///< on when the check declares `lookahead = true` (model/check.hpp), else off
};

/// How Replan goes on after a refuted candidate.
enum class replan_mode : std::uint8_t {
    restart,     ///< a fresh solver with the new constraints, as in the paper
    incremental, ///< keep the solver and what it learnt, add the constraints
    batch,       ///< collect the nogoods of up to k candidates, then restart (the paper's REPL/FILT hybrid)
};

/// One check's strategy, as a run-time value (what tools parse and print).
struct strategy_choice {
    strategy_kind kind = strategy_kind::none;
    bool lookahead = false;
    replan_mode mode = replan_mode::restart;
    bool operator==(const strategy_choice&) const = default;
};

/// What a policy makes of a candidate. The engine acts on the strongest verdict
/// of the composition (the order below).
enum class verdict : std::uint8_t {
    accept,  ///< nothing against it
    discard, ///< infeasible: exclude this candidate and go on in the same search
    forbid,  ///< infeasible: what the hook forbade is added to the running search now; go on
    restart, ///< infeasible: search again from a fresh solver with everything forbidden so far
};

/// No check of this policy's check: the candidates of the problem without it.
template <class Check> struct Unchecked {
    using check = Check;
    static constexpr std::string_view name = "none";
    static constexpr strategy_choice choice{};
};

/// Pre: evaluate the check on its whole input space before search; forbid the
/// failing inputs at every step with compact support clauses.
template <class Check> struct Pre {
    using check = Check;
    static constexpr std::string_view name = "pre";
    static constexpr strategy_choice choice{strategy_kind::pre};
    template <class Ctx> void prepare(Ctx& ctx) { ctx.forbid_failing_inputs(); }
};

/// Interleaved: evaluate the check inside the search as soon as a step's inputs
/// are assigned; a failure becomes a nogood over exactly those inputs. With
/// look-ahead, once all inputs but one are assigned, the failing values of the
/// last one are ruled out before they are tried. By default the check decides
/// (lookahead::as_declared): look-ahead trades check evaluations for conflicts,
/// which pays where evaluations are cheap against the search.
template <class Check, lookahead Lookahead = lookahead::as_declared> struct Interleaved {
    using check = Check;
    static constexpr std::string_view name = Lookahead == lookahead::on ? "int-la" : "int";
    static constexpr strategy_choice choice{strategy_kind::interleaved, Lookahead == lookahead::on};
    /// Whether this policy looks ahead on its check.
    static constexpr bool looks_ahead =
        Lookahead == lookahead::on || (Lookahead == lookahead::as_declared && declares_lookahead_v<Check>);
    template <class Ctx> void interleave(Ctx& ctx) { ctx.watch(looks_ahead); }
};

/// Filter: enumerate candidates, discard those whose history fails the check.
template <class Check> struct Filter {
    using check = Check;
    static constexpr std::string_view name = "filt";
    static constexpr strategy_choice choice{strategy_kind::filter};
    template <class Ctx> verdict on_candidate(Ctx& ctx) { return ctx.holds() ? verdict::accept : verdict::discard; }
};

/// Replan: post-check each candidate; a failing input is forbidden at every
/// step and the search goes on (see replan_mode).
template <class Check, replan_mode Mode = replan_mode::restart> struct Replan {
    using check = Check;
    static constexpr std::string_view name = Mode == replan_mode::restart       ? "repl"
                                             : Mode == replan_mode::incremental ? "repl-inc"
                                                                                : "repl-batch";
    static constexpr strategy_choice choice{strategy_kind::replan, false, Mode};
    static constexpr replan_mode mode = Mode;
    template <class Ctx> verdict on_candidate(Ctx& ctx) {
        if (ctx.forbid_failures() == 0) return verdict::accept;
        if constexpr (Mode == replan_mode::incremental) return verdict::forbid;
        if constexpr (Mode == replan_mode::batch) // the k-th refutation since the last restart restarts
            return ctx.refuted_since_restart() + 1 >= static_cast<std::uint64_t>(ctx.options().batch)
                       ? verdict::restart
                       : verdict::discard;
        return verdict::restart;
    }
};

} // namespace hybrid
