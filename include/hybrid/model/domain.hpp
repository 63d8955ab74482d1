#pragma once
// What a domain type provides, checked member by member so that a mistake gives
// one sentence naming the missing piece:
//     struct domain {
//         using instance = ...;                         // the instance data
//         using fluents  = hybrid::list<...>;
//         using actions  = hybrid::list<...>;
//         using checks   = hybrid::list<...>;           // may be empty
//         static void initial(auto& s);                 // S0
//         static void goal(auto& g);                    // S_n
//         static void step_rules(auto& s);              // optional: which actions share a step
//         static void invariants(auto& s);              // optional: clauses on every state
//         static void implied(auto& s);                 // optional: clauses every reachable state keeps
//         using goal_bound = ...;                       // optional: see below
//     };
// A goal bound is a type like a check's: static void reads(auto& r) names the
// fluents it reads, and static int steps(const instance&, std::span<const int>
// values) returns a lower bound on the steps from any state with these values
// to a goal state (hybrid::model::unreachable, INT_MAX: none). It must never exceed the
// true distance (admissible), or plans are lost; the state-space search drops
// a state of depth t at makespan n when t + steps > n (search/states/bounds.hpp).
// steps may take a third argument, const hybrid::enforced_checks<domain>&, to rely
// on a check only where every state the search keeps passes it.
// A goal bound may instead be a sum of terms, `using goal_bound = hybrid::sum_of<T...>;`
// (or a type derived from it):
// each term reads fluents as a check does (split per object with `using per = ...;`)
// and returns its part, static int steps(const instance&, int object, std::span<const
// int> values) (or with a fourth argument, const hybrid::enforced_checks<domain>&); the
// sum over every ground term is the bound, and must be admissible. A term's input space
// must be small (model/goal_terms.hpp tabulates it): then the SAT encoding states the
// bound as clauses too (encode/goal_terms.hpp), in S_t of makespan n "the sum is at
// most n - t", besides the state-space search's pruning.
// An implied clause (s.clause, s.never, as in invariants) holds in S0 and in every
// state that steps reach from it, whatever the invariants: the actions keep it, so it
// forbids nothing. The SAT encoding adds them to every state (lemmas that CDCL would
// otherwise learn anew in each state, solve_options::implied_clauses); a clause that
// does not hold loses plans, which model::broken_implied (explore.hpp) finds on a small
// instance.
// A step is any set of actions the step rules allow. Unless they ask for one
// (s.at_least_one(...)), that includes the empty set: a no-op step, which
// changes nothing and counts toward the makespan.
#include <concepts>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

#include "action.hpp"
#include "check.hpp"
#include "fluent.hpp"
#include "list.hpp"

namespace hybrid {

/// Whether D names a goal bound (using goal_bound = ...;).
template <class D> constexpr bool has_goal_bound = requires { typename D::goal_bound; };

/// A goal bound written as the sum of its terms (see above).
template <class... T> struct sum_of { using terms = list<T...>; };

/// Whether D's goal bound is a sum of terms: hybrid::sum_of, or a type derived from it.
template <class D>
constexpr bool has_goal_terms = [] {
    if constexpr (has_goal_bound<D>) return requires {
            typename D::goal_bound::terms;
        };
    else
        return false;
}();

/// Which of D's checks every state the search keeps passes, by the strategies of
/// the run (Pre, Interleaved; not Filter, Replan or none): what a goal bound may
/// rely on. One flag per entry of D::checks.
template <class D> class enforced_checks {
public:
    explicit enforced_checks(std::vector<bool> by_kind) : by_kind_(std::move(by_kind)) {}
    template <class C> bool holds() const {
        static_assert(contains_v<C, typename D::checks>,
                      "hybrid: enforced_checks<D>::holds<C>: C is not one of D's checks");
        constexpr std::size_t k = index_of_v<C, typename D::checks>;
        return k < by_kind_.size() && by_kind_[k];
    }

private:
    std::vector<bool> by_kind_;
};

namespace detail {
template <class L> struct all_fluents;
template <class... F> struct all_fluents<list<F...>> : std::bool_constant<(fluent<F> && ...)> {};
template <class L> struct all_actions;
template <class... A> struct all_actions<list<A...>> : std::bool_constant<(action_type<A> && ...)> {};
template <class L, class I> struct all_checks;
template <class... C, class I> struct all_checks<list<C...>, I> : std::bool_constant<(check_type<C, I> && ...)> {};
template <class D, class T>
constexpr bool goal_term_type = requires(const typename D::instance& in, std::span<const int> v) {
    { T::steps(in, 0, v) } -> std::convertible_to<int>;
}
|| requires(const typename D::instance& in, std::span<const int> v, const enforced_checks<D>& e) {
    { T::steps(in, 0, v, e) } -> std::convertible_to<int>;
};
template <class D, class L> struct all_goal_terms;
template <class D, class... T>
struct all_goal_terms<D, list<T...>> : std::bool_constant<(goal_term_type<D, T> && ...)> {};
template <class L> struct is_list : std::false_type {};
template <class... T> struct is_list<list<T...>> : std::true_type {};
} // namespace detail

template <class D> concept domain_type = requires {
    typename D::instance;
    typename D::fluents;
    typename D::actions;
    typename D::checks;
};

/// One static_assert per rule, each naming what is wrong.
template <class D> constexpr bool check_domain() {
    static_assert(
        requires { typename D::instance; }, "hybrid: a domain must name its instance type: using instance = ...;");
    static_assert(
        requires {
            typename D::fluents;
            requires detail::is_list<typename D::fluents>::value;
        },
        "hybrid: a domain must list its fluents: using fluents = hybrid::list<...>;");
    static_assert(
        requires {
            typename D::actions;
            requires detail::is_list<typename D::actions>::value;
        },
        "hybrid: a domain must list its actions: using actions = hybrid::list<...>;");
    static_assert(
        requires {
            typename D::checks;
            requires detail::is_list<typename D::checks>::value;
        },
        "hybrid: a domain must list its checks: using checks = hybrid::list<...>; (empty if none)");
    // The rules on the entries only once the lists exist, so that a missing
    // list gives its one sentence rather than "no type named ...".
    if constexpr (requires {
                      typename D::instance;
                      requires detail::is_list<typename D::fluents>::value;
                      requires detail::is_list<typename D::actions>::value;
                      requires detail::is_list<typename D::checks>::value;
                  }) {
        static_assert(detail::all_fluents<typename D::fluents>::value,
                      "hybrid: every entry of Domain::fluents must derive from boolean_fluent<args<...>> or "
                      "functional_fluent<args<...>, Values>");
        static_assert(detail::all_actions<typename D::actions>::value,
                      "hybrid: every action must derive from hybrid::action<args<...>> and have static constexpr "
                      "std::string_view name");
        static_assert(detail::all_checks<typename D::checks, typename D::instance>::value,
                      "hybrid: every check needs static constexpr std::string_view name and static bool feasible(const "
                      "instance&, int object, std::span<const int> values)");
        if constexpr (has_goal_terms<D>)
            static_assert(detail::all_goal_terms<D, typename D::goal_bound::terms>::value,
                          "hybrid: each term of a goal bound hybrid::sum_of<...> needs static int steps(const "
                          "instance&, int object, std::span<const int> values) (or with a fourth argument, const "
                          "hybrid::enforced_checks<domain>&) and static void reads(auto& r) (or reads(r, object) "
                          "with using per = ...;)");
        else if constexpr (has_goal_bound<D>)
            static_assert(
                requires(const typename D::instance& in, std::span<const int> v) {
                    { D::goal_bound::steps(in, v) } -> std::convertible_to<int>;
                } ||
                    requires(const typename D::instance& in, std::span<const int> v, const enforced_checks<D>& e) {
                        { D::goal_bound::steps(in, v, e) } -> std::convertible_to<int>;
                    },
                "hybrid: a domain's goal_bound needs static int steps(const instance&, std::span<const int> values) "
                "(or with a third argument, const hybrid::enforced_checks<domain>&) and static void reads(auto& r)");
    }
    return true;
}

} // namespace hybrid
