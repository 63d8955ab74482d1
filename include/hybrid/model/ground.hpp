#pragma once
// The lowered, plain-data form of a domain + instance: what the encoder, the
// simulator and the strategies work on. No types of the domain survive here;
// atoms and actions are integer ranges (STYLE: plain data inside, types outside).
#include <cassert>
#include <cstdint>
#include <string>
#include <vector>

namespace hybrid::model {

/// A literal over one step's frame: a state atom at step t (index < num_atoms),
/// or an action at step t (index >= num_atoms, action = index - num_atoms).
struct literal {
    std::int32_t index = 0;
    bool negated = false;
    constexpr literal operator!() const { return {index, !negated}; }
    constexpr bool operator==(const literal&) const = default;
};

/// A functional fluent grounded on one argument tuple: atoms [first, first+size)
/// of which exactly one holds in every state.
struct value_group {
    std::int32_t first = 0;
    std::int32_t size = 0;
};

/// `action ∧ conditions → target` where conditions are state literals at t and
/// the target is a state literal at t+1. An effect without conditions fires with
/// its action.
struct effect {
    std::int32_t action = 0;
    std::vector<literal> conditions;
    literal target;
};

/// Action groups for step rules: at most one member per step, an "or" of the group
/// usable in rules, and at least one member when required.
struct action_group {
    std::vector<std::int32_t> actions;
    bool at_most_one = false;
    bool at_least_one = false;
};

/// One read of a check: a boolean atom (size 0, value 0/1), or a value group
/// (value = index in the group). With `relevant_if` >= 0 the input matters only
/// when that (boolean) input of the same check is 1; otherwise its value is
/// taken as 0 and it is left out of nogoods (a lifted leg's cell, for balance).
struct check_input {
    std::int32_t first = 0;
    std::int32_t size = 0; ///< 0 for a boolean atom
    std::int32_t relevant_if = -1;
    std::int32_t domain() const { return size == 0 ? 2 : size; }
};

/// One grounded check: check type `kind` (index in the domain's check list),
/// split on `object` (0 when not split), reading `inputs` in one state. The
/// check applies only to states where every guard literal holds (L_leg: the
/// leg is grounded).
struct ground_check {
    std::int32_t kind = 0;
    std::int32_t object = 0;
    std::vector<literal> guards;
    std::vector<check_input> inputs;

    /// Whether input i matters under `values` (see check_input::relevant_if).
    template <class Values> bool relevant(std::size_t i, const Values& values) const {
        return inputs[i].relevant_if < 0 || values[inputs[i].relevant_if] == 1;
    }
    /// The index of canonicalize(values) in the input space (first input slowest), with
    /// values left as they are: Pre's walk over a whole space calls it once per input.
    template <class Values> std::uint64_t canonical_key(const Values& values) const {
        std::uint64_t k = 0;
        for (std::size_t i = 0; i < inputs.size(); ++i) {
            const std::int32_t when = inputs[i].relevant_if;
            const bool counts = when < 0 || holds_canonically(static_cast<std::size_t>(when), values);
            k = k * static_cast<std::uint64_t>(inputs[i].domain()) + static_cast<std::uint64_t>(counts ? values[i] : 0);
        }
        return k;
    }
    /// Steps `values` to the next tuple of its first `digits` inputs, the last of them
    /// fastest (the input space's order when digits is every input); after the last
    /// tuple it wraps to all 0.
    template <class Values> void advance(Values& values, std::size_t digits) const {
        for (std::size_t i = digits; i-- > 0;) {
            if (++values[i] < inputs[i].domain()) break;
            values[i] = 0;
        }
    }
    /// Sets the irrelevant inputs to 0, so that equal situations share one cache entry.
    template <class Values> void canonicalize(Values& values) const {
        for (std::size_t i = 0; i < inputs.size(); ++i)
            if (!relevant(i, values)) values[i] = 0;
    }

private:
    /// Whether boolean input j is 1 after canonicalize: its condition (an earlier input,
    /// as read_when requires) is 1 after canonicalize too.
    template <class Values> bool holds_canonically(std::size_t j, const Values& values) const {
        for (;;) {
            if (values[j] != 1) return false;
            const std::int32_t when = inputs[j].relevant_if;
            if (when < 0) return true;
            assert(static_cast<std::size_t>(when) < j);
            j = static_cast<std::size_t>(when);
        }
    }
};

struct ground_problem {
    // state
    std::int32_t num_atoms = 0;
    std::vector<std::string> atom_names;
    std::vector<value_group> groups; ///< exactly-one per state
    std::vector<bool> initial;       ///< S0, one value per atom
    // actions
    std::int32_t num_actions = 0;
    std::vector<std::string> action_names;          ///< canonical: name(arg,...)
    std::vector<bool> enabled;                      ///< static applicability
    std::vector<std::vector<literal>> step_clauses; ///< over state(t) and actions(t)
    std::vector<effect> effects;
    std::vector<action_group> action_groups;
    std::vector<std::pair<std::int32_t, std::int32_t>>
        exclusive_groups; ///< no member of one with a member of the other
    // every state
    std::vector<std::vector<literal>> invariants;        ///< clauses over one state
    std::vector<std::vector<literal>> state_at_most_one; ///< at most one true, per state
    /// Clauses over one state that every reachable state satisfies anyway (the domain's
    /// `implied` hook): lemmas for the SAT search, which the state-space search and the
    /// validation of plans need not test. broken_implied (explore.hpp) checks the claim.
    std::vector<std::vector<literal>> implied;
    // final state
    std::vector<std::vector<literal>> goal; ///< clauses over S_n
    // checks
    std::vector<std::string> check_names; ///< per kind
    std::vector<ground_check> checks;
    // the domain's admissible distance to the goal (optional, model/domain.hpp)
    std::vector<check_input> goal_bound_inputs; ///< what it reads, as a check would
    /// A goal bound written as a sum of terms (hybrid::sum_of): each ground term, as a
    /// check's ground form (kind: the term's index in the sum; no guards).
    std::vector<ground_check> goal_terms;

    literal state(std::int32_t atom, bool value = true) const { return {atom, !value}; }
    literal action(std::int32_t a, bool value = true) const { return {num_atoms + a, !value}; }
    bool is_action(literal l) const { return l.index >= num_atoms; }
};

} // namespace hybrid::model
