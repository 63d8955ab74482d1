#pragma once
// Composing policies: the rules a composition must satisfy, each a sentence,
// and what the composition needs of the engine (which hooks any policy has).
#include <array>
#include <string_view>
#include <type_traits>

#include "../model/list.hpp"
#include "policies.hpp"
#include "table.hpp"

namespace hybrid::strategy {

/// A policy: names its check and its label; hooks are optional (policies.hpp).
template <class P> concept policy = requires {
    typename P::check;
    { P::name } -> std::convertible_to<std::string_view>;
};

template <class P, class Ctx> concept prepares = requires(P& p, Ctx& c) { p.prepare(c); };
template <class P, class Ctx> concept interleaves = requires(P& p, Ctx& c) { p.interleave(c); };
template <class P, class Ctx> concept vets = requires(P& p, Ctx& c) {
    { p.on_candidate(c) } -> std::same_as<verdict>;
};

/// The run-time description of a policy: its choice if it is a built-in one.
/// The one rule on Replan: its policies in one planner agree on how the search
/// goes on (restart, incremental or batch). Checked at compile time for a
/// planner type and at run time for a strategy spec.
constexpr bool replan_modes_agree(const strategy_choice* first, const strategy_choice* last) {
    const strategy_choice* seen = nullptr;
    for (auto* c = first; c != last; ++c)
        if (c->kind == strategy_kind::replan) {
            if (seen && seen->mode != c->mode) return false;
            seen = c;
        }
    return true;
}

template <class P> constexpr strategy_choice choice_of() {
    if constexpr (requires {
                      { P::choice } -> std::convertible_to<strategy_choice>;
                  })
        return P::choice;
    else
        return {};
}

template <class D, class... P> struct composition {
    using checks = typename D::checks;
    static constexpr std::size_t num_checks = size_v<checks>;

    static constexpr bool are_policies = (policy<P> && ...);
    static_assert(are_policies,
                  "hybrid::planner: every argument after the domain (and the search) must be a policy such as "
                  "Pre<Check>, Interleaved<Check>, Filter<Check> or Replan<Check>, not a check type");

    template <class Q> static constexpr bool names_a_check() {
        if constexpr (policy<Q>)
            return contains_v<typename Q::check, checks>;
        else
            return true; // reported above
    }
    static_assert((names_a_check<P>() && ...),
                  "hybrid::planner: a policy names a check that the domain does not have (see Domain::checks)");

    template <class Q> static constexpr std::size_t index() {
        if constexpr (policy<Q>)
            return index_of_v<typename Q::check, checks>;
        else
            return num_checks;
    }
    static constexpr bool each_check_once = [] {
        std::array<int, num_checks + 1> n{};
        ((++n[index<P>()]), ...);
        for (std::size_t k = 0; k < num_checks; ++k)
            if (n[k] > 1) return false;
        return true;
    }();
    static_assert(each_check_once, "hybrid::planner: a check is given two policies; give each check at most one");

    static constexpr bool modes_agree = [] {
        std::array<strategy_choice, sizeof...(P) + 1> c{choice_of<P>()...};
        return strategy::replan_modes_agree(c.data(), c.data() + sizeof...(P));
    }();
    static_assert(modes_agree, "hybrid::planner: all Replan policies of one planner must use the same replan_mode");

    static constexpr bool valid = are_policies && each_check_once && modes_agree;

    /// The choice of each check of the domain (none where no policy names it).
    static constexpr std::array<strategy_choice, num_checks> choices = [] {
        std::array<strategy_choice, num_checks + 1> c{};
        ((c[index<P>()] = choice_of<P>()), ...);
        std::array<strategy_choice, num_checks> out{};
        for (std::size_t k = 0; k < num_checks; ++k) out[k] = c[k];
        return out;
    }();
    /// The label of each check's policy (the statistics' strategy names).
    static constexpr std::array<std::string_view, num_checks> names = [] {
        std::array<std::string_view, num_checks + 1> n{};
        for (auto& x : n) x = "none";
        ((n[index<P>()] = P::name), ...);
        std::array<std::string_view, num_checks> out{};
        for (std::size_t k = 0; k < num_checks; ++k) out[k] = n[k];
        return out;
    }();

    /// The composition as run-time data, for tools and for searches that read a table.
    static strategy_table table() { return table_of(choices, names); }
};

} // namespace hybrid::strategy
