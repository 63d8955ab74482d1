#pragma once
// Run-time choice among compile-time planners, for tools: every assignment of
// the catalogue's strategies (strategy/catalogue.hpp) to the domain's checks
// is its own planner<Domain, Policies...>, and a run-time assignment picks one.
// Type erasure sits here, at the tool boundary, and nowhere in the planners:
//
//     auto p = hybrid::make_planner<legged::domain>(instance, hybrid::parse_strategy_spec(spec, names));
//     hybrid::solve_result r = p->solve(options);
//
// With k checks that is 8^k planner types; a user who wants one combination
// writes its planner type directly (planner.hpp) and instantiates one. A
// program that dispatches in several places compiles them once:
//
//     HYBRID_EXTERN_PLANNERS(legged::domain);       // in a header: made elsewhere
//     HYBRID_INSTANTIATE_PLANNERS(legged::domain);  // in one source file: made here
#include <array>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "detail/gcc_false_positives.hpp"
#include "planner.hpp"
#include "strategy/catalogue.hpp"
#include "strategy/spec.hpp"

HYBRID_GCC_FALSE_POSITIVES_OFF
namespace hybrid {

namespace detail {

template <class D, class Policies> struct planner_of;
template <class D, class... P> struct planner_of<D, list<P...>> { using type = planner<D, P...>; };

template <class List, class P> struct append;
template <class... T, class P> struct append<list<T...>, P> { using type = list<T..., P>; };

template <class L> struct composable;
template <class D, class... P> struct composable<planner_of<D, list<P...>>> {
    static constexpr bool value = [] {
        std::array<strategy_choice, sizeof...(P) + 1> c{strategy::choice_of<P>()...};
        return strategy::replan_modes_agree(c.data(), c.data() + sizeof...(P));
    }();
};

/// Walks the checks, choosing a catalogue policy for each from the run-time choices.
template <class D, class Remaining, class Chosen> struct dispatcher;
template <class D, class... Chosen> struct dispatcher<D, list<>, list<Chosen...>> {
    template <class Choices, class F> static auto run(const Choices&, std::size_t, F& f) {
        using P = planner<D, Chosen...>;
        if constexpr (composable<planner_of<D, list<Chosen...>>>::value) {
            return f(static_cast<P*>(nullptr));
        } else {
            // A composition the rules refuse never runs (not even as a planner that checks nothing).
            throw usage_error("all Replan checks of one planner must use the same mode (repl, repl-inc or repl-batch)");
            return f(static_cast<planner<D>*>(nullptr)); // the result type of the others
        }
    }
};
template <class D, class C, class... Rest, class Chosen> struct dispatcher<D, list<C, Rest...>, Chosen> {
    template <class Choices, class F> static auto run(const Choices& choices, std::size_t k, F& f) {
        return pick(choices, k, f, std::make_index_sequence<strategy::catalogue_size>{});
    }
    template <std::size_t I>
    using next = dispatcher<D, list<Rest...>, typename append<Chosen, at_t<strategy::catalogue<C>, I>>::type>;
    template <class Choices, class F, std::size_t... I>
    static auto pick(const Choices& choices, std::size_t k, F& f, std::index_sequence<I...>) {
        using result = decltype(next<0>::run(choices, k + 1, f));
        const std::size_t want = strategy::catalogue_index(choices[k]);
        if constexpr (std::is_void_v<result>) {
            ((want == I ? (next<I>::run(choices, k + 1, f), 0) : 0), ...);
        } else {
            std::optional<result> out;
            ((want == I ? (out.emplace(next<I>::run(choices, k + 1, f)), 0) : 0), ...);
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

/// A planner whose composition was chosen at run time.
template <class D> class any_planner {
public:
    virtual ~any_planner() = default;
    virtual solve_result solve(const solve_options& opt = {}) const = 0;
    virtual void write_dimacs(std::ostream& out, const solve_options& opt = {}) const = 0;
    virtual std::optional<std::string> validate(const plan& p, bool with_checks = true) const = 0;
    virtual strategy::strategy_table strategies() const = 0;
    virtual const model::ground_problem& problem() const = 0;
    virtual const typename D::instance& instance() const = 0;
};

namespace detail {
template <class P> class erased_planner final : public any_planner<typename P::domain> {
public:
    explicit erased_planner(const typename P::instance_type& in) : p_(in) {}
    solve_result solve(const solve_options& opt) const override { return p_.solve(opt); }
    void write_dimacs(std::ostream& out, const solve_options& opt) const override { p_.write_dimacs(out, opt); }
    std::optional<std::string> validate(const plan& p, bool with_checks) const override {
        return p_.validate(p, with_checks);
    }
    strategy::strategy_table strategies() const override { return P::strategies(); }
    const model::ground_problem& problem() const override { return p_.problem(); }
    const typename P::instance_type& instance() const override { return p_.instance(); }

private:
    P p_;
};
} // namespace detail

/// The planner that the choices (one per check of D, e.g. from parse_strategy_spec) name.
template <class D>
std::unique_ptr<any_planner<D>> make_planner(const typename D::instance& in,
                                             const std::vector<strategy_choice>& choices) {
    return with_planner<D>(choices, [&]<class P>(P*) -> std::unique_ptr<any_planner<D>> {
        return std::make_unique<detail::erased_planner<P>>(in);
    });
}

/// The check names of a domain, in order (the names SPEC strings use).
template <class D> std::vector<std::string> check_names() {
    std::vector<std::string> names;
    for_each_type<typename D::checks>([&]<class C>(C*) { names.emplace_back(C::name); });
    return names;
}

} // namespace hybrid

// What every planner of D runs: the SAT engine cores (strategy/engine_core.hpp) and the
// solver with D's check propagator. A unit that declares them extern compiles only the
// thin per-composition hosts around them (hybrid-plan's legged unit, with the state-space
// engine extern too: 678 KB of code against 411 KB, 13 % less compile time).
#define HYBRID_DETAIL_ENGINES(D, EXTERN)                                                                               \
    EXTERN template class hybrid::sat::solver<hybrid::strategy::check_propagator<D>>;                                  \
    EXTERN template class hybrid::strategy::engine_core<D, false, false>;                                              \
    EXTERN template class hybrid::strategy::engine_core<D, true, false>;                                               \
    EXTERN template class hybrid::strategy::engine_core<D, false, true>;                                               \
    EXTERN template class hybrid::strategy::engine_core<D, true, true>

/// Declares that make_planner<D> (with every planner of D) and the engines its planners
/// run are instantiated in another translation unit, by HYBRID_INSTANTIATE_PLANNERS(D).
#define HYBRID_EXTERN_PLANNERS(D)                                                                                      \
    HYBRID_DETAIL_ENGINES(D, extern);                                                                                  \
    extern template std::unique_ptr<::hybrid::any_planner<D>> hybrid::make_planner<D>(                                 \
        const D::instance&, const std::vector<::hybrid::strategy_choice>&)
/// Instantiates make_planner<D>, with every planner of D and their engines, in this
/// translation unit.
#define HYBRID_INSTANTIATE_PLANNERS(D)                                                                                 \
    HYBRID_DETAIL_ENGINES(D, );                                                                                        \
    template std::unique_ptr<::hybrid::any_planner<D>> hybrid::make_planner<D>(                                        \
        const D::instance&, const std::vector<::hybrid::strategy_choice>&)
HYBRID_GCC_FALSE_POSITIVES_ON
