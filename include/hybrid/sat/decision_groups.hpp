#pragma once
// Groups of variables decided before the activity order, one group after another: the
// chronological order of planning as satisfiability (Rintanen, "Planning as
// satisfiability: heuristics", AIJ 2012), where a group is a step's actions. The first
// group with an unassigned variable gives the decision: its most active unassigned
// variable, true while no variable of the group is true (the step gets an action), else
// with its saved phase. So the search extends a plan from its first step on, as a
// forward state-space search does, and learns as CDCL does.
//
// Invariant (open_holds): every group before the open one (open_, the first group that
// may have an unassigned variable) has all of its variables assigned. Backtracking keeps
// it by reopening the group of each variable it unassigns.
#include <algorithm>
#include <cassert>
#include <cstdint>
#include <span>
#include <vector>

#include "types.hpp"

namespace hybrid::sat {

class decision_groups {
public:
    bool empty() const { return begin_.size() <= 1; }
    std::size_t size() const { return begin_.size() - 1; }

    /// Adds a group after the others. A variable belongs to one group at most.
    void add(std::span<const var> vars) {
        const auto g = static_cast<std::int32_t>(size());
        for (var v : vars) {
            if (static_cast<std::size_t>(v) >= group_of_.size()) group_of_.resize(static_cast<std::size_t>(v) + 1, -1);
            assert(group_of_[v] < 0);
            group_of_[v] = g;
            vars_.push_back(v);
        }
        begin_.push_back(static_cast<std::uint32_t>(vars_.size()));
        fixed_true_.push_back(0);
    }

    /// v was unassigned: its group may give decisions again.
    void reopen(var v) {
        if (static_cast<std::size_t>(v) >= group_of_.size()) return;
        const std::int32_t g = group_of_[v];
        if (g >= 0 && static_cast<std::uint32_t>(g) < open_) open_ = static_cast<std::uint32_t>(g);
    }

    /// Requires: the invariant above, under `values` (per literal code: > 0 true, < 0 false).
    /// The decision of the first group with an unassigned variable, or no_lit when every
    /// group is assigned; phase[v] is 1 when v's saved phase is negated.
    lit pick(const std::int8_t* values, const double* activity, const std::uint8_t* phase) {
        assert(open_holds(values));
        for (; open_ < size(); ++open_) {
            var best = -1;
            bool some_true = fixed_true_[open_] != 0;
            for (std::uint32_t i = begin_[open_]; i < begin_[open_ + 1]; ++i) {
                const var v = vars_[i];
                const std::int8_t x = values[lit::positive(v).code];
                some_true = some_true || x > 0;
                if (x == 0 && (best < 0 || activity[v] > activity[best])) best = v;
            }
            if (best >= 0) return lit::make(best, some_true && phase[best] != 0);
        }
        return no_lit;
    }

    /// Drops the variables assigned for good (at level 0): `value(v)` > 0 true, < 0 false,
    /// 0 unassigned. The groups stay, possibly empty, and a group keeps knowing that one
    /// of its variables is true.
    template <class Value> void drop(Value&& value) {
        std::uint32_t j = 0, from = 0;
        for (std::size_t g = 0; g < size(); ++g) {
            const std::uint32_t to = begin_[g + 1];
            for (std::uint32_t i = from; i < to; ++i) {
                const std::int8_t x = value(vars_[i]);
                if (x == 0) {
                    vars_[j++] = vars_[i];
                    continue;
                }
                group_of_[vars_[i]] = -1;
                if (x > 0) fixed_true_[g] = 1;
            }
            from = to;
            begin_[g + 1] = j;
        }
        vars_.resize(j);
    }

    /// The invariant: the groups before the open one are assigned (for assert).
    bool open_holds(const std::int8_t* values) const {
        for (std::uint32_t i = 0; i < begin_[std::min<std::size_t>(open_, size())]; ++i)
            if (values[lit::positive(vars_[i]).code] == 0) return false;
        return true;
    }

private:
    std::vector<var> vars_;                // the groups back to back
    std::vector<std::uint32_t> begin_{0};  // group g is vars_[begin_[g], begin_[g + 1])
    std::vector<std::int32_t> group_of_;   // per variable: its group, or -1
    std::vector<std::uint8_t> fixed_true_; // per group: a variable dropped by drop() was true
    std::uint32_t open_ = 0;               // the first group that may have an unassigned variable
};

} // namespace hybrid::sat
