#pragma once
// Inputs of a check forbidden in every state (Replan's constraints): kept
// across restarts, each added once, and turned into one clause per state.
#include <cstdint>
#include <set>
#include <vector>

#include "../encode/encoder.hpp"
#include "../model/ground.hpp"
#include "pre.hpp"

namespace hybrid::strategy {

struct nogood {
    std::int32_t check;      ///< the ground check
    std::vector<int> values; ///< canonical input values
    auto operator<=>(const nogood&) const = default;
};

class nogood_store {
public:
    /// Adds ng unless known; true when it is new.
    bool add(nogood ng) {
        if (!known_.insert(ng).second) return false;
        all_.push_back(std::move(ng));
        return true;
    }
    const std::vector<nogood>& all() const { return all_; }
    /// Those not yet in the current solver: [applied(), all().size()).
    std::size_t applied() const { return applied_; }
    void mark_applied() { applied_ = all_.size(); }
    void mark_none_applied() { applied_ = 0; }

    /// "Not these inputs in state t".
    static std::vector<sat::lit> clause(const model::ground_problem& g, const encode::encoder& enc, const nogood& ng,
                                        int t) {
        const auto& gc = g.checks[ng.check];
        std::vector<sat::lit> c;
        for (auto gl : gc.guards) c.push_back(~enc.state_lit(t, gl));
        for (std::size_t i = 0; i < gc.inputs.size(); ++i)
            if (gc.relevant(i, ng.values))
                c.push_back(~enc.state_lit(t, detail::input_literal(gc.inputs[i], ng.values[i], true)));
        return c;
    }

private:
    std::vector<nogood> all_;
    std::set<nogood> known_;
    std::size_t applied_ = 0;
};

} // namespace hybrid::strategy
