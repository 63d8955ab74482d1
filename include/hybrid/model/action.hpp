#pragma once
// Actions: a type with a name, its parameters, and a `define` that states its
// preconditions and effects for one argument tuple through an action context
// (model/context.hpp). `applicable` (optional) is static applicability: an
// argument tuple it refuses is never part of a plan (a blocked cell).
//     struct lift : hybrid::action<hybrid::args<leg>> {
//         static constexpr std::string_view name = "lift";
//         static void define(auto& a, int l) { ... }
//     };
#include <string_view>

#include "list.hpp"

namespace hybrid {

template <class Args> struct action { using params = Args; };

template <class A> concept action_type = requires {
    typename A::params;
    { A::name } -> std::convertible_to<std::string_view>;
};

} // namespace hybrid
