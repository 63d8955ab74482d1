#pragma once
// The terms of a goal bound written as a sum (hybrid::sum_of, model/domain.hpp),
// tabulated once: each ground term's value on every input of its small input space,
// indexed as a check's inputs are (ground_check::canonical_key). From here on the
// bound is plain data: the state-space search adds table entries
// (search/states/bounds.hpp) and the SAT encoding states the sum as clauses
// (encode/goal_terms.hpp).
#include <algorithm>
#include <cstdint>
#include <exception>
#include <span>
#include <string>
#include <vector>

#include "../error.hpp"
#include "domain.hpp"
#include "ground.hpp"

namespace hybrid::model {

/// One ground term's values, by canonical key; `max` is the largest.
struct goal_term_table {
    std::vector<int> values;
    int max = 0;
};

/// The largest input space of one ground term that is tabulated, and the largest value.
inline constexpr std::uint64_t goal_term_space_limit = std::uint64_t{1} << 20;
inline constexpr int goal_term_value_limit = 1 << 16;

/// Every ground term of D's goal bound (D::goal_bound = sum_of<...>), tabulated.
/// enforced_by_kind: per check kind, whether every state the search keeps passes it
/// (enforced_checks). Throws usage_error for a space over the limit and check_error for
/// a term that throws or returns a value outside [0, goal_term_value_limit).
template <class D>
std::vector<goal_term_table> tabulate_goal_terms(const typename D::instance& in, const ground_problem& g,
                                                 std::vector<bool> enforced_by_kind) {
    static_assert(has_goal_terms<D>, "tabulate_goal_terms: D's goal bound is not a hybrid::sum_of");
    const enforced_checks<D> checked(std::move(enforced_by_kind));
    std::vector<goal_term_table> out;
    out.reserve(g.goal_terms.size());
    std::vector<int> values;
    for (const auto& gt : g.goal_terms) {
        std::uint64_t space = 1;
        for (const auto& x : gt.inputs) {
            space *= static_cast<std::uint64_t>(x.domain());
            if (space > goal_term_space_limit)
                throw usage_error("term " + std::to_string(gt.kind) + " of the goal bound (object " +
                                  std::to_string(gt.object) + ") reads more than " +
                                  std::to_string(goal_term_space_limit) + " inputs; a term reads a few fluents");
        }
        goal_term_table table;
        table.values.assign(space, 0);
        values.assign(gt.inputs.size(), 0);
        for (std::uint64_t k = 0; k < space; ++k) {
            if (const std::uint64_t same = gt.canonical_key(values); same != k) {
                table.values[k] = table.values[same]; // an irrelevant input was not 0: a copy
            } else {
                int v = 0;
                std::int32_t kind = 0;
                for_each_type<typename D::goal_bound::terms>([&]<class T>(T*) {
                    if (kind++ != gt.kind) return;
                    const std::span<const int> vals(values);
                    try {
                        if constexpr (requires { T::steps(in, gt.object, vals, checked); })
                            v = T::steps(in, gt.object, vals, checked);
                        else
                            v = T::steps(in, gt.object, vals);
                    } catch (const std::exception& e) {
                        throw check_error("term " + std::to_string(gt.kind) + " of the goal bound threw (object " +
                                          std::to_string(gt.object) + "): " + e.what());
                    }
                });
                if (v < 0 || v >= goal_term_value_limit)
                    throw check_error("term " + std::to_string(gt.kind) + " of the goal bound returned " +
                                      std::to_string(v) + " (object " + std::to_string(gt.object) +
                                      "); a term's steps are in 0.." + std::to_string(goal_term_value_limit - 1));
                table.values[k] = v;
                table.max = std::max(table.max, v);
            }
            gt.advance(values, values.size());
        }
        out.push_back(std::move(table));
    }
    return out;
}

} // namespace hybrid::model
