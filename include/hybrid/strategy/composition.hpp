#pragma once
// Composing policies: the strategy of each check of the domain, computed at
// compile time, and the rules a composition must satisfy, each a sentence.
#include <array>
#include <type_traits>

#include "../model/list.hpp"
#include "policies.hpp"

namespace hybrid::strategy {

template <class P>
concept policy = requires {
    typename P::check;
    { P::kind } -> std::convertible_to<strategy_kind>;
};

template <class D, class... P> struct composition {
    using checks = typename D::checks;
    static constexpr std::size_t num_checks = size_v<checks>;

    static_assert((policy<P> && ...),
                  "hybrid::planner: every argument after the domain must be a policy: Pre<C>, Interleaved<C>, Filter<C> or Replan<C>");
    static_assert((contains_v<typename P::check, checks> && ...),
                  "hybrid::planner: a policy names a check that the domain does not have (see Domain::checks)");
    static constexpr bool each_check_once = [] {
        std::array<int, num_checks + 1> n{};
        ((++n[index_of_v<typename P::check, checks>]), ...);
        for (std::size_t k = 0; k < num_checks; ++k)
            if (n[k] > 1) return false;
        return true;
    }();
    static_assert(each_check_once, "hybrid::planner: a check is given two policies; give each check at most one");

    /// The strategy of each check kind (none when no policy names it).
    static constexpr std::array<strategy_kind, num_checks> kinds = [] {
        std::array<strategy_kind, num_checks> k{};
        ((k[index_of_v<typename P::check, checks>] = P::kind), ...);
        return k;
    }();
    static constexpr std::array<bool, num_checks> lookaheads = [] {
        std::array<bool, num_checks> k{};
        [[maybe_unused]] auto set = []<class Q>(std::array<bool, num_checks>& a, Q*) {
            if constexpr (Q::kind == strategy_kind::interleaved) a[index_of_v<typename Q::check, checks>] = Q::uses_lookahead;
        };
        (set(k, static_cast<P*>(nullptr)), ...);
        return k;
    }();

    static constexpr replan_mode mode = [] {
        replan_mode m = replan_mode::restart;
        [[maybe_unused]] auto take = []<class Q>(replan_mode& out, Q*) {
            if constexpr (Q::kind == strategy_kind::replan) out = Q::mode;
        };
        (take(m, static_cast<P*>(nullptr)), ...);
        return m;
    }();
    static constexpr bool modes_agree = [] {
        bool ok = true;
        [[maybe_unused]] auto test = []<class Q>(bool& o, Q*) {
            if constexpr (Q::kind == strategy_kind::replan) o = o && Q::mode == mode;
        };
        (test(ok, static_cast<P*>(nullptr)), ...);
        return ok;
    }();
    static_assert(modes_agree, "hybrid::planner: all Replan policies of one planner must use the same replan_mode");

};

} // namespace hybrid::strategy
