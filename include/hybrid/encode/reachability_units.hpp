#pragma once
// The reachability bounds (model/reachability.hpp) as clauses: on S_t, every
// fact that cannot hold yet (earliest > t) is false, and with the goal on S_n,
// every fact too far from it (t + to_goal > n) is false. Both hold in every
// plan of the exact semantics, so the clauses are implied: the models, and so
// the plans and their counts, stay the same. What changes is what the search
// has to learn: a fact the analysis rules out is fixed before the first
// decision instead of costing conflicts.
#include <cstdint>
#include <vector>

#include "../model/ground.hpp"
#include "../model/reachability.hpp"
#include "../model/state_variables.hpp"

namespace hybrid::encode {

class reachability_units {
public:
    /// "Fact f does not hold" on an atom: which atom, and its sign.
    struct refuted_fact {
        std::int32_t atom;
        bool atom_value;   ///< the value the atom must not have
        std::int32_t fact; ///< its fact of model::state_variables
    };

    explicit reachability_units(const model::ground_problem& g) : r_(model::analyse_reachability(g)) {
        const model::state_variables vars(g);
        for (std::int32_t x = 0; x < vars.size(); ++x)
            for (std::int32_t v = 0; v < vars.domain(x); ++v) {
                const std::int32_t f = vars.fact(x, v);
                if (r_.earliest[f] == 0 && r_.to_goal[f] == 0) continue; // never ruled out
                facts_.push_back({vars.atom_of(x, v), !vars.is_boolean(x) || v == 1, f});
            }
    }

    /// The facts that some state may rule out, with their bounds.
    const std::vector<refuted_fact>& facts() const { return facts_; }

    /// Whether fact k can hold on S_t of a plan of makespan n (n < 0: no goal yet).
    bool may_hold(const refuted_fact& k, int t, int n) const {
        return n < 0 ? r_.earliest[k.fact] <= t : r_.may_hold(k.fact, t, n);
    }

private:
    model::reachability r_;
    std::vector<refuted_fact> facts_;
};

} // namespace hybrid::encode
