#pragma once
// Run-time choice among compile-time planners: every assignment of the eight
// strategy choices (strategy/spec.hpp) to the domain's checks is instantiated
// as its own planner<Domain, Policies...>, and solve_with picks the one that
// a run-time assignment names. With k checks that is 8^k planners; they share
// the two search engines (with and without the Interleaved propagator), so
// each one costs little to compile. A user who wants one combination only
// writes the planner type directly (planner.hpp).
#include <vector>

#include "planner.hpp"
#include "strategy/spec.hpp"

namespace hybrid {

namespace detail {

template <class C, int Choice> struct policy_for;
template <class C> struct policy_for<C, 0> { using type = void; };
template <class C> struct policy_for<C, 1> { using type = Pre<C>; };
template <class C> struct policy_for<C, 2> { using type = Interleaved<C>; };
template <class C> struct policy_for<C, 3> { using type = Interleaved<C, lookahead::on>; };
template <class C> struct policy_for<C, 4> { using type = Filter<C>; };
template <class C> struct policy_for<C, 5> { using type = Replan<C>; };
template <class C> struct policy_for<C, 6> { using type = Replan<C, replan_mode::incremental>; };
template <class C> struct policy_for<C, 7> { using type = Replan<C, replan_mode::batch>; };

inline int choice_index(const strategy_choice& c) {
    switch (c.kind) {
    case strategy_kind::none: return 0;
    case strategy_kind::pre: return 1;
    case strategy_kind::interleaved: return c.lookahead ? 3 : 2;
    case strategy_kind::filter: return 4;
    case strategy_kind::replan: return c.mode == replan_mode::restart ? 5 : c.mode == replan_mode::incremental ? 6 : 7;
    }
    return 0;
}

template <class D, class Policies> struct planner_of;
template <class D, class... P> struct planner_of<D, list<P...>> { using type = planner<D, P...>; };

template <class List, class P> struct append { using type = List; };
template <class... T, class P>
    requires(!std::is_void_v<P>)
struct append<list<T...>, P> { using type = list<T..., P>; };

template <class... P> constexpr bool replan_modes_agree() {
    bool seen = false, ok = true;
    replan_mode m{};
    [[maybe_unused]] auto test = [&]<class Q>(Q*) {
        if constexpr (Q::kind == strategy_kind::replan) {
            if (seen && Q::mode != m) ok = false;
            seen = true;
            m = Q::mode;
        }
    };
    (test(static_cast<P*>(nullptr)), ...);
    return ok;
}
template <class L> struct modes_agree;
template <class... P> struct modes_agree<list<P...>> : std::bool_constant<replan_modes_agree<P...>()> {};

/// Walks the checks, choosing a policy for each from the run-time choices.
template <class D, class Remaining, class Chosen> struct dispatcher;
template <class D, class Chosen> struct dispatcher<D, list<>, Chosen> {
    template <class F> static auto run(const std::vector<strategy_choice>&, std::size_t, F&& f) {
        if constexpr (modes_agree<Chosen>::value)
            return f(static_cast<typename planner_of<D, Chosen>::type*>(nullptr));
        else
            return f(static_cast<typename planner_of<D, list<>>::type*>(nullptr));  // refused by parse_strategy_spec
    }
};
template <class D, class C, class... Rest, class Chosen> struct dispatcher<D, list<C, Rest...>, Chosen> {
    template <class F> static auto run(const std::vector<strategy_choice>& choices, std::size_t k, F&& f) {
        return pick(choices, k, f, std::make_integer_sequence<int, 8>{});
    }
    template <class F, int... I>
    static auto pick(const std::vector<strategy_choice>& choices, std::size_t k, F& f,
                               std::integer_sequence<int, I...>) {
        using result = std::remove_cvref_t<decltype(dispatcher<D, list<Rest...>, Chosen>::run(choices, k + 1, f))>;
        const int want = choice_index(choices[k]);
        if constexpr (std::is_void_v<result>) {
            ((want == I ? (dispatcher<D, list<Rest...>, typename append<Chosen, typename policy_for<C, I>::type>::type>::run(
                               choices, k + 1, f),
                           0)
                        : 0),
             ...);
        } else {
            std::optional<result> out;
            ((want == I ? (out.emplace(dispatcher<D, list<Rest...>,
                                                  typename append<Chosen, typename policy_for<C, I>::type>::type>::run(
                               choices, k + 1, f)),
                           0)
                        : 0),
             ...);
            return std::move(*out);
        }
    }
};

} // namespace detail

/// Calls f(static_cast<planner<D, Policies...>*>(nullptr)) with the planner
/// type that the choices (one per check of D, in order) name.
template <class D, class F> auto with_planner(const std::vector<strategy_choice>& choices, F&& f) {
    if (choices.size() != size_v<typename D::checks>)
        throw usage_error("with_planner: one strategy choice per check of the domain is needed");
    return detail::dispatcher<D, typename D::checks, list<>>::run(choices, 0, f);
}

/// The check names of a domain, in order (the names SPEC strings use).
template <class D> std::vector<std::string> check_names() {
    std::vector<std::string> names;
    for_each_type<typename D::checks>([&]<class C>(C*) { names.emplace_back(C::name); });
    return names;
}

} // namespace hybrid
