#pragma once
// Admissible distances of a state to the goal. A state at depth t of a search
// at makespan n is dropped when t + distance > n.
//   goal_distance        generic: the largest of the variables' projection
//                        distances (model/reachability.hpp)
//   domain_goal_bound<D> the domain's own bound (D::goal_bound, model/domain.hpp),
//                        for what a projection cannot see (a rod moves only once
//                        both arms hold it); a sum of terms from their tables;
//                        empty when D has none
#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "../../model/domain.hpp"
#include "../../model/goal_terms.hpp"
#include "../../model/ground.hpp"
#include "../../model/reachability.hpp"
#include "../../model/state_variables.hpp"
#include "input_reader.hpp"

namespace hybrid::search::states {

class goal_distance {
public:
    goal_distance(const model::state_variables& vars, const model::reachability& r) {
        for (std::int32_t x = 0; x < vars.size(); ++x) {
            std::vector<int> d(vars.domain(x));
            bool informative = false;
            for (std::int32_t v = 0; v < vars.domain(x); ++v) {
                d[v] = r.to_goal[vars.fact(x, v)];
                informative = informative || d[v] != 0;
            }
            if (!informative) continue;
            vars_.push_back(x);
            table_.push_back(std::move(d));
        }
    }

    /// A lower bound on the steps from v to a goal state (model::unreachable: none).
    int operator()(const std::int32_t* v) const {
        int h = 0;
        for (std::size_t k = 0; k < vars_.size(); ++k) h = std::max(h, table_[k][v[vars_[k]]]);
        return h;
    }

private:
    std::vector<std::int32_t> vars_;
    std::vector<std::vector<int>> table_;
};

template <class D, bool = has_goal_bound<D>, bool = has_goal_terms<D>> class domain_goal_bound {
public:
    static constexpr bool active = false;
    domain_goal_bound(const typename D::instance&, const model::ground_problem&, const model::state_variables&,
                      std::vector<bool>) {}
};

template <class D> class domain_goal_bound<D, true, false> {
public:
    static constexpr bool active = true;
    /// Requires: g is the lowering of D on in (it holds the bound's inputs);
    /// enforced: per check kind, whether every state the search keeps passes it.
    domain_goal_bound(const typename D::instance& in, const model::ground_problem& g,
                      const model::state_variables& vars, std::vector<bool> enforced)
        : in_(&in), reader_(g.goal_bound_inputs, vars, "the domain's goal_bound"), enforced_(std::move(enforced)) {}

    /// D's lower bound on the steps from v to a goal state (model::unreachable: none).
    int operator()(const std::int32_t* v) {
        reader_.read(v, values_);
        const std::span<const int> values(values_);
        if constexpr (requires { D::goal_bound::steps(*in_, values, enforced_); })
            return D::goal_bound::steps(*in_, values, enforced_);
        else
            return D::goal_bound::steps(*in_, values);
    }

private:
    const typename D::instance* in_;
    input_reader reader_;
    enforced_checks<D> enforced_;
    std::vector<int> values_;
};

/// A bound written as a sum of terms: each ground term's table entry, added.
template <class D> class domain_goal_bound<D, true, true> {
public:
    static constexpr bool active = true;
    /// Requires: g is the lowering of D on in; enforced as above.
    domain_goal_bound(const typename D::instance& in, const model::ground_problem& g,
                      const model::state_variables& vars, std::vector<bool> enforced)
        : g_(&g), tables_(model::tabulate_goal_terms<D>(in, g, std::move(enforced))) {
        for (const auto& gt : g.goal_terms) readers_.emplace_back(gt.inputs, vars, "a term of the domain's goal_bound");
    }

    /// D's lower bound on the steps from v to a goal state.
    int operator()(const std::int32_t* v) {
        int h = 0;
        for (std::size_t k = 0; k < readers_.size(); ++k) {
            if (tables_[k].max == 0) continue;
            readers_[k].read(v, values_);
            h += tables_[k].values[g_->goal_terms[k].canonical_key(values_)];
        }
        return h;
    }

private:
    const model::ground_problem* g_;
    std::vector<model::goal_term_table> tables_;
    std::vector<input_reader> readers_;
    std::vector<int> values_;
};

} // namespace hybrid::search::states
