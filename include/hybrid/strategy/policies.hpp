#pragma once
// The four ways to bring a low-level check into planning (Schüller, Patoglu,
// Erdem, "Levels of Integration between Low-Level Reasoning and Task
// Planning"), as policy types given to the planner:
//     hybrid::planner<legged::domain, hybrid::Pre<legged::leg_reach>, hybrid::Interleaved<legged::balance>>
// A check given no policy is not checked.
#include <cstdint>

namespace hybrid {

enum class strategy_kind : std::uint8_t { none, pre, interleaved, filter, replan };

enum class lookahead : std::uint8_t { off, on };

/// How Replan goes on after a refuted candidate.
enum class replan_mode : std::uint8_t {
    restart,      ///< a fresh solver with the new constraints, as in the paper
    incremental,  ///< keep the solver and what it learnt, add the constraints
    batch,        ///< collect the nogoods of up to k candidates, then restart (the paper's REPL/FILT hybrid)
};

/// Pre: evaluate the check on its whole input space before search; forbid the
/// failing inputs at every step with compact support clauses.
template <class Check> struct Pre {
    using check = Check;
    static constexpr strategy_kind kind = strategy_kind::pre;
};

/// Interleaved: evaluate the check inside the search as soon as a step's inputs
/// are assigned; a failure becomes a nogood over exactly those inputs. With
/// look-ahead, once all inputs but one are assigned, the failing values of the
/// last one are ruled out before they are tried.
template <class Check, lookahead Lookahead = lookahead::off> struct Interleaved {
    using check = Check;
    static constexpr strategy_kind kind = strategy_kind::interleaved;
    static constexpr bool uses_lookahead = Lookahead == lookahead::on;
};

/// Filter: enumerate candidates, discard those whose history fails the check.
template <class Check> struct Filter {
    using check = Check;
    static constexpr strategy_kind kind = strategy_kind::filter;
};

/// Replan: post-check each candidate; a failing input is forbidden at every
/// step and the search goes on (see replan_mode).
template <class Check, replan_mode Mode = replan_mode::restart> struct Replan {
    using check = Check;
    static constexpr strategy_kind kind = strategy_kind::replan;
    static constexpr replan_mode mode = Mode;
};

} // namespace hybrid
