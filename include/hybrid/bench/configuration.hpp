#pragma once
// The planner configurations of a benchmark, given as a Boost.Hana tuple of
// planner types and turned into run-time values (a label, a SPEC, a run
// function), so that the sweep itself is written once for all of them:
//
//     namespace hana = boost::hana;
//     auto configs = hybrid::bench::configurations<legged::domain>(hana::tuple_t<
//         hybrid::planner<legged::domain, hybrid::Filter<legged::leg_reach>, hybrid::Filter<legged::balance>>,
//         hybrid::bench::labelled<"PRE+INT", hybrid::planner<legged::domain, hybrid::Pre<legged::leg_reach>,
//                                                             hybrid::Interleaved<legged::balance>>>>);
//
// Each element instantiates one specialised planner; list only those measured. A
// planner of another search than SAT is labelled with its name: "INT/states".
#include <algorithm>
#include <functional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <boost/hana/core/is_a.hpp>
#include <boost/hana/for_each.hpp>
#include <boost/hana/tuple.hpp>
#include <boost/hana/type.hpp>

#include "../dispatch.hpp"
#include "../error.hpp"
#include "label.hpp"

namespace hybrid::bench {

/// A string usable as a template argument (labelled<"PRE+INT", P>).
template <std::size_t N> struct fixed_string {
    char text[N]{};
    constexpr fixed_string(const char (&s)[N]) { std::copy_n(s, N, text); }
    constexpr std::string_view view() const { return {text, N - 1}; }
};

/// A planner with an explicit label instead of the derived one.
template <fixed_string Label, class Planner> struct labelled {
    using planner = Planner;
    static constexpr std::string_view label = Label.view();
};

/// What the benchmark needs of a planner type.
template <class P, class D> concept bench_planner = requires(const typename D::instance& in, const solve_options& opt) {
    { P::strategies() } -> std::same_as<strategy::strategy_table>;
    { P(in).solve(opt).stats } -> std::convertible_to<statistics>;
};

/// One configuration, as a run-time value.
template <class Instance> struct configuration {
    std::string label; ///< "PRE+INT", the name tables and --configs use
    std::string spec;  ///< "leg=pre,bal=int", the hybrid-plan --strategy form
    std::function<statistics(const Instance&, const solve_options&)> run;
};

namespace detail {
template <class T> struct unlabelled { using planner = T; };
template <fixed_string L, class P> struct unlabelled<labelled<L, P>> { using planner = P; };
/// "" for the SAT search, the default; "/states" for the state-space search.
template <class P> std::string search_suffix() {
    if constexpr (requires { P::search_type::name; })
        if (std::string_view(P::search_type::name) != "sat") return "/" + std::string(P::search_type::name);
    return "";
}
} // namespace detail

/// The configurations of domain D that `types` (a hana::tuple_t of planner
/// types, each possibly labelled<...>) lists, in order.
template <class D, class Types> std::vector<configuration<typename D::instance>> configurations(Types types) {
    static_assert(boost::hana::is_a<boost::hana::tuple_tag, Types>,
                  "hybrid::bench::configurations: pass the planners as a boost::hana::tuple_t<...>");
    std::vector<configuration<typename D::instance>> out;
    boost::hana::for_each(types, [&](auto t) {
        using element = typename decltype(t)::type;
        using P = typename detail::unlabelled<element>::planner;
        static_assert(bench_planner<P, D>,
                      "hybrid::bench::configurations: each element must be a planner of the benchmarked domain "
                      "(P(instance).solve(options) and static P::strategies())");
        const auto table = P::strategies();
        std::string label;
        if constexpr (requires { element::label; })
            label = std::string(element::label);
        else
            label = configuration_label(table) + detail::search_suffix<P>();
        out.push_back(
            {label, configuration_spec(table, check_names<D>()),
             [](const typename D::instance& in, const solve_options& opt) { return P(in).solve(opt).stats; }});
    });
    for (std::size_t i = 0; i < out.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (out[i].label == out[j].label)
                throw usage_error("hybrid::bench::configurations: two configurations are labelled '" + out[i].label +
                                  "'");
    return out;
}

} // namespace hybrid::bench
