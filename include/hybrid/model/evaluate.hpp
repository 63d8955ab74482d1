#pragma once
// Reading a check's input values from a state, and calling the check type that
// a ground check belongs to (a runtime kind to its compile-time type).
#include <cstdint>
#include <span>
#include <vector>

#include "check.hpp"
#include "ground.hpp"
#include "list.hpp"

namespace hybrid::model {

/// The values a ground check reads in `state` (one per input).
inline void read_inputs(const ground_check& c, const std::vector<bool>& state, std::vector<int>& values) {
    values.clear();
    for (const auto& in : c.inputs) {
        if (in.size == 0) {
            values.push_back(state[in.first] ? 1 : 0);
        } else {
            int v = 0;
            while (v < in.size && !state[in.first + v]) ++v;
            values.push_back(v);
        }
    }
    c.canonicalize(values);
}

/// Whether the ground check applies to `state` (all its guards hold).
inline bool applies(const ground_check& c, const std::vector<bool>& state) {
    for (literal g : c.guards)
        if (state[g.index] == g.negated) return false;
    return true;
}

/// Calls the feasibility function of check type number `kind` of the domain.
template <class D>
bool evaluate_check(const typename D::instance& in, std::int32_t kind, int object, std::span<const int> values) {
    bool result = false;
    std::int32_t k = 0;
    for_each_type<typename D::checks>([&]<class C>(C*) {
        if (k++ == kind) result = C::feasible(in, object, values);
    });
    return result;
}

} // namespace hybrid::model
