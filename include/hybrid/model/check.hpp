#pragma once
// Low-level checks. A check is a type that declares what it reads and how to
// decide it; from the declaration alone the library enumerates its input space
// (Pre), watches its inputs and builds nogoods (Interleaved), evaluates it on a
// history (Filter, Replan) and caches it:
//     struct leg_reach {
//         static constexpr std::string_view name = "leg";
//         using per = leg;                                 // optional: one check per leg
//         static void reads(auto& r, int l) {              // fluents of one state
//             r.template read<grounded>(l); r.template read<leg_at>(l); r.template read<cm_at>();
//         }
//         static bool feasible(const instance&, int l, std::span<const int> v);
//     };
// A check may also declare guards, `r.template guard<grounded>(true, l)`: it
// applies only to states where they hold (they are not inputs of feasible).
// `static constexpr bool object_independent = true` says that the answer does
// not depend on the object, so that all objects share one cache.
// Each read contributes one value: 0/1 for a boolean fluent, the value's index
// for a functional one. Optional: `static std::vector<std::uint8_t>
// precompute(const instance&, int object)`, a dedicated batch computation of the
// whole input space (first read slowest), used by Pre instead of one call per input.
//
// Optional: `static void explain(const instance&, int object, std::span<const int> v,
// hybrid::check_explanation& e)`, called on a failing input v (canonical: an input
// that does not matter is 0). e starts as v itself — each input that matters
// allows its value only, the others allow every value — and the hook may allow
// more values (never fewer). Contract (soundness): every input that e covers
// fails too. The nogoods built from the failure then rule out more inputs at
// once: an input that allows every value leaves the nogood (Interleaved and
// Replan); one that allows several values adds the others as a disjunction
// (Replan's forbidden inputs; Interleaved keeps it as its value); the guards
// always stay, since the check applies only where they hold. Without the
// hook, or with solve_options::check_explanations off, a nogood is the failing
// input. Debug builds try a few covered inputs of each explanation.
//
// Optional: `static constexpr bool lookahead = true`, the check's default for
// Interleaved (strategy/policies.hpp, lookahead::as_declared): also evaluate it
// when all inputs but one are assigned, and rule out the last one's failing
// values before the search tries them. It costs evaluations (up to the open
// input's domain per look) and saves conflicts: declare it for a check that is
// cheap against a conflict, where measured to pay.
#include <concepts>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "check_explanation.hpp"

namespace hybrid {

/// Marks a check that is not split per object.
struct whole_state {
    static constexpr int fixed_size = 1;
};

namespace detail {
template <class C> struct check_split { using type = whole_state; };
template <class C>
    requires requires { typename C::per; }
struct check_split<C> {
    using type = typename C::per;
};
} // namespace detail

/// The object set a check is split on (whole_state when it is not split).
template <class C> using check_split_t = typename detail::check_split<C>::type;

template <class C, class Instance> concept check_type = requires(const Instance& in, std::span<const int> v) {
    { C::name } -> std::convertible_to<std::string_view>;
    { C::feasible(in, 0, v) } -> std::convertible_to<bool>;
};

template <class C>
constexpr bool object_independent_v = [] {
    if constexpr (requires { C::object_independent; })
        return static_cast<bool>(C::object_independent);
    else
        return false;
}();

/// Whether check C asks Interleaved to look ahead by default (see above).
template <class C>
constexpr bool declares_lookahead_v = [] {
    if constexpr (requires { C::lookahead; })
        return static_cast<bool>(C::lookahead);
    else
        return false;
}();

template <class C, class Instance> concept batch_precomputed = requires(const Instance& in) {
    { C::precompute(in, 0) } -> std::convertible_to<std::vector<std::uint8_t>>;
};

/// A check with the optional `explain` hook (see above).
template <class C, class Instance>
concept explained_check = requires(const Instance& in, std::span<const int> v, check_explanation& e) {
    { C::explain(in, 0, v, e) } -> std::same_as<void>;
};

} // namespace hybrid
