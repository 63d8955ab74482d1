#pragma once
// Inputs of a check forbidden in every state (Replan's constraints): kept
// across restarts, each added once, and turned into one clause per state.
#include <algorithm>
#include <cstdint>
#include <set>
#include <vector>

#include "../encode/encoder.hpp"
#include "../model/ground.hpp"

namespace hybrid::strategy {

/// A forbidden set of inputs of one ground check, as its clause over one state
/// (explanation_clause.hpp): the negated guards and the inputs' literals.
struct nogood {
    std::int32_t check;                 ///< the ground check
    std::vector<model::literal> clause; ///< over one state
    bool operator<(const nogood& o) const {
        if (check != o.check) return check < o.check;
        return std::lexicographical_compare(clause.begin(), clause.end(), o.clause.begin(), o.clause.end(),
                                            [](model::literal a, model::literal b) {
                                                return a.index != b.index ? a.index < b.index : a.negated < b.negated;
                                            });
    }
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
    static std::vector<sat::lit> clause(const encode::encoder& enc, const nogood& ng, int t) {
        std::vector<sat::lit> c;
        c.reserve(ng.clause.size());
        for (auto l : ng.clause) c.push_back(enc.state_lit(t, l));
        return c;
    }

private:
    std::vector<nogood> all_;
    std::set<nogood> known_;
    std::size_t applied_ = 0;
};

} // namespace hybrid::strategy
