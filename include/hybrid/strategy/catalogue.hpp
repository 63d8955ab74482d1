#pragma once
// The built-in strategies, in one table: the policy template of each, from
// which the names that strategy specs use ("leg=pre,bal=int"), the labels of
// tables and statistics, and the run-time dispatch (dispatch.hpp) are all
// generated. A strategy added here is known everywhere.
#include <array>
#include <cstddef>
#include <string_view>

#include "../model/list.hpp"
#include "policies.hpp"

namespace hybrid::strategy {

/// The built-in policies for check C, in the order of their catalogue index.
template <class C>
using catalogue = list<Unchecked<C>, Pre<C>, Interleaved<C>, Interleaved<C, lookahead::on>, Filter<C>, Replan<C>,
                       Replan<C, replan_mode::incremental>, Replan<C, replan_mode::batch>>;

inline constexpr std::size_t catalogue_size = size_v<catalogue<void>>;

namespace detail {
template <class... P> constexpr auto names_of(list<P...>*) {
    return std::array<std::string_view, sizeof...(P)>{P::name...};
}
template <class... P> constexpr auto choices_of(list<P...>*) {
    return std::array<strategy_choice, sizeof...(P)>{P::choice...};
}
} // namespace detail

/// Catalogue index i: its name in strategy specs, and its choice.
inline constexpr std::array<std::string_view, catalogue_size> catalogue_names =
    detail::names_of(static_cast<catalogue<void>*>(nullptr));
inline constexpr std::array<strategy_choice, catalogue_size> catalogue_choices =
    detail::choices_of(static_cast<catalogue<void>*>(nullptr));

/// The catalogue index of a choice (every strategy_choice value is in it).
constexpr std::size_t catalogue_index(const strategy_choice& c) {
    for (std::size_t i = 0; i < catalogue_size; ++i)
        if (catalogue_choices[i] == c) return i;
    return 0;
}

static_assert(catalogue_names[0] == "none" && catalogue_choices[0] == strategy_choice{},
              "the catalogue starts with the strategy of an unchecked check");

} // namespace hybrid::strategy
