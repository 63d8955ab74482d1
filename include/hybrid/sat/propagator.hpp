#pragma once
// The propagator hook: a user type, given to solver<Propagator> at compile time, that
// takes part in the search (in the spirit of IPASIR-UP, Fazekas, Niemetz, Preiner,
// Kirchweger, Szeider & Biere, SAT 2023, and CaDiCaL's ExternalPropagator). Every
// callback is optional: the solver detects each with a requires-expression and calls
// only those that exist, so solver<void> and a solver whose propagator has no callbacks
// compile to the same search loop.
//
// `S` below is the solver type, hybrid::sat::solver<P>; the propagator receives it by
// reference in every callback and may read the assignment through it (value, level,
// decision_level).
//
// void notify_assignment(S&, lit l)
//     Called once for every assignment of a variable the propagator observes
//     (S::observe), right after the assignment, in trail order, level-0 assignments
//     included (a variable that already has a level-0 value when observe is called is
//     notified from inside observe). `l` is the literal that became true; its level is
//     S::level(l.variable()). The propagator must not add clauses here: it records and
//     answers later, in propagate.
//
// void notify_new_decision_level(S&)
//     Called after a new decision level is opened, so that decision_level() is already
//     the new level, and before the decision literal of that level is notified. An
//     assumption that is already true opens an empty level, which is notified too.
//
// void notify_backtrack(S&, int new_level)
//     Called after every assignment above new_level was undone (decision_level() is
//     new_level). When a solve call ends, the solver backtracks to level 0 and calls
//     notify_backtrack(s, 0), even if it was at level 0 already.
//
// void propagate(S&)
//     Called whenever unit propagation reaches a fixpoint without a conflict. It may call
//     S::add_clause_during_search any number of times (clauses over existing variables).
//     The solver integrates the clauses in order, each under the assignment left by the
//     previous one: a clause false under the assignment is a conflict (the solver
//     backjumps to the highest level of its literals; if only one literal sits at that
//     level the clause is a unit at the second-highest level, so it backjumps there and
//     propagates it; otherwise it analyses the conflict as usual); a unit clause (one
//     unassigned literal, the others false) propagates its literal with the clause as
//     reason, after backjumping to the highest level of its false literals if that is
//     below the current level; any other clause is attached with correctly chosen
//     watches. An empty clause, or one false at level 0, makes the formula unsat.
//     Propagation then resumes, and propagate is called again at the next fixpoint,
//     until it adds nothing.
//
// bool check_model(S&)
//     Called when every variable is assigned and propagation is at a fixpoint (after
//     propagate added nothing). Return true to accept the assignment as a model. To
//     refuse it, add at least one clause that is false under the assignment and return
//     false: the clauses are integrated as in propagate and the search goes on. Refusing
//     without adding a falsified clause is a contract violation: the solver backtracks
//     to level 0 and throws std::logic_error. Clauses added while accepting are
//     integrated too, and the search goes on if any of them changed the assignment.
//
// A clause added with clause_kind::learnt may later be deleted by reduction (never while
// it is the reason of an assignment); clause_kind::permanent clauses are never deleted
// and count as irredundant (num_clauses).
#include <concepts>
#include <type_traits>

#include "types.hpp"

namespace hybrid::sat {

/// A type usable as solver<P>'s propagator: a non-const class type. All callbacks are optional.
template <class P> concept propagator = std::is_class_v<P> && !std::is_const_v<P>;

namespace detail {
template <class P, class S> concept notifies_assignment = !std::is_void_v<P> && requires(P & p, S& s, lit l) {
    p.notify_assignment(s, l);
};
template <class P, class S> concept notifies_new_decision_level = !std::is_void_v<P> && requires(P & p, S& s) {
    p.notify_new_decision_level(s);
};
template <class P, class S> concept notifies_backtrack = !std::is_void_v<P> && requires(P & p, S& s, int level) {
    p.notify_backtrack(s, level);
};
template <class P, class S> concept propagates = !std::is_void_v<P> && requires(P & p, S& s) { p.propagate(s); };
template <class P, class S> concept checks_model = !std::is_void_v<P> && requires(P & p, S& s) {
    { p.check_model(s) } -> std::convertible_to<bool>;
};

// A member with a callback's name that cannot be called as the contract says is a typo
// or a wrong signature; the solver rejects it with a static_assert naming the expected form.
template <class P> concept names_notify_assignment = requires { &P::notify_assignment; };
template <class P> concept names_notify_new_decision_level = requires { &P::notify_new_decision_level; };
template <class P> concept names_notify_backtrack = requires { &P::notify_backtrack; };
template <class P> concept names_propagate = requires { &P::propagate; };
template <class P> concept names_check_model = requires { &P::check_model; };
} // namespace detail

} // namespace hybrid::sat
