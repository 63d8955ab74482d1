#pragma once
// Fluents: boolean (holds or not, per argument tuple) or functional (exactly one
// value of a set per argument tuple: a leg is at exactly one cell). A user
// derives a type from one of these:
//     struct grounded : hybrid::boolean_fluent<hybrid::args<leg>> {};
//     struct leg_at   : hybrid::functional_fluent<hybrid::args<leg>, cell> {};
#include "list.hpp"

namespace hybrid {

template <class Args> struct boolean_fluent {
    using params = Args;
    using value_set = void;
};

template <class Args, class Values> struct functional_fluent {
    using params = Args;
    using value_set = Values;
};

template <class F> concept fluent = requires {
    typename F::params;
    typename F::value_set;
};

template <class F> inline constexpr bool is_functional_v = !std::is_void_v<typename F::value_set>;

} // namespace hybrid
