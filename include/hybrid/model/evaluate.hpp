#pragma once
// Reading a check's input values from a state, and calling the check type that
// a ground check belongs to (a runtime kind to its compile-time type).
#include <cstdint>
#include <span>
#include <type_traits>
#include <vector>

#include "check.hpp"
#include "ground.hpp"
#include "list.hpp"

namespace hybrid::model {

/// The values a ground check reads in `state` (one per input).
template <class Holds>
    requires std::is_invocable_r_v<bool, Holds&, std::int32_t>
void read_inputs(const ground_check& c, Holds&& holds, std::vector<int>& values) {
    values.clear();
    for (const auto& in : c.inputs) {
        if (in.size == 0) {
            values.push_back(holds(in.first) ? 1 : 0);
        } else {
            int v = 0;
            while (v < in.size && !holds(in.first + v)) ++v;
            values.push_back(v);
        }
    }
    c.canonicalize(values);
}
inline void read_inputs(const ground_check& c, const std::vector<bool>& state, std::vector<int>& values) {
    read_inputs(
        c, [&](std::int32_t a) { return static_cast<bool>(state[a]); }, values);
}

/// Whether the ground check applies (all its guards hold) in the state where
/// atom a has the value holds(a).
template <class Holds>
    requires std::is_invocable_r_v<bool, Holds&, std::int32_t>
bool applies(const ground_check& c, Holds&& holds) {
    for (literal g : c.guards)
        if (holds(g.index) == g.negated) return false;
    return true;
}
inline bool applies(const ground_check& c, const std::vector<bool>& state) {
    return applies(c, [&](std::int32_t a) { return static_cast<bool>(state[a]); });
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

/// Whether check type number `kind` of the domain has an `explain` hook.
template <class D> bool explains_check(std::int32_t kind) {
    bool result = false;
    std::int32_t k = 0;
    for_each_type<typename D::checks>([&]<class C>(C*) {
        if (k++ == kind) result = explained_check<C, typename D::instance>;
    });
    return result;
}

/// Calls the `explain` hook of check type number `kind` on its failing input
/// `values` (nothing when it has none).
template <class D>
void explain_check(const typename D::instance& in, std::int32_t kind, int object, std::span<const int> values,
                   check_explanation& e) {
    std::int32_t k = 0;
    for_each_type<typename D::checks>([&]<class C>(C*) {
        if constexpr (explained_check<C, typename D::instance>)
            if (k == kind) C::explain(in, object, values, e);
        ++k;
    });
}

} // namespace hybrid::model
