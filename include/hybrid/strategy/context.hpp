#pragma once
// What a policy's hooks may do (policies.hpp): a context bound to the policy's
// check, handed to each hook by the engine. It forwards to the engine's
// services, which own the formula, the check cache and the candidate under
// judgement. One context type for every engine, so that a policy's hooks are
// compiled once per policy, not once per composition.
#include <cstddef>
#include <cstdint>

#include "options.hpp"

namespace hybrid::strategy {

/// What an engine offers the hooks (strategy/engine_core.hpp implements it).
class engine_services {
public:
    virtual const solve_options& options() const = 0;
    virtual void forbid_failing_inputs(std::int32_t kind) = 0;
    virtual void watch(std::int32_t kind, bool lookahead) = 0;
    virtual bool candidate_holds(std::int32_t kind) = 0;
    virtual std::size_t forbid_failures(std::int32_t kind) = 0;
    virtual std::uint64_t refuted_since_restart() const = 0;

protected:
    ~engine_services() = default;
};

class check_context {
public:
    check_context(engine_services& e, std::int32_t kind) : e_(&e), kind_(kind) {}

    /// The check's index in Domain::checks.
    std::int32_t check_kind() const { return kind_; }
    const solve_options& options() const { return e_->options(); }

    // --- in prepare() ---
    /// Evaluates the check on its whole input space (or its batch precomputation)
    /// and forbids the failing inputs in every state.
    void forbid_failing_inputs() { e_->forbid_failing_inputs(kind_); }

    // --- in interleave() ---
    /// Evaluates the check inside the SAT search (with look-ahead: rules out the
    /// failing values of a last unassigned input).
    void watch(bool lookahead) { e_->watch(kind_, lookahead); }

    // --- in on_candidate() ---
    /// Whether the check passes in every state of the candidate's history (stops at the first failure).
    bool holds() { return e_->candidate_holds(kind_); }
    /// Records every failing input of the check in the candidate's history as
    /// forbidden in every state (added when the verdict is forbid or restart);
    /// returns the number of failures.
    std::size_t forbid_failures() { return e_->forbid_failures(kind_); }
    /// Candidates refuted since the search last started afresh.
    std::uint64_t refuted_since_restart() const { return e_->refuted_since_restart(); }

private:
    engine_services* e_;
    std::int32_t kind_;
};

} // namespace hybrid::strategy
