#pragma once
// The host of a composition of policies: engine<D, P...> holds the policies and
// hands their hooks (policies.hpp) to the core that builds the formula and runs
// the SAT search (engine_core.hpp). What the composition needs is decided at
// compile time:
//
//   a policy with interleave()   the solver carries the check propagator
//                                (interleaved.hpp); otherwise only a model hook
//                                (model_hook.hpp): no variable observed, no propagation
//   a policy with prepare()      Pre's precomputation (pre.hpp) before the first formula
//   a policy with on_candidate() every total assignment is post-checked and judged
//                                (the strongest verdict wins); otherwise no post-check
//
// Only the hook calls are compiled per composition; the core is shared by
// every composition with the same needs.
#include <algorithm>
#include <cstdint>
#include <tuple>
#include <type_traits>

#include "composition.hpp"
#include "context.hpp"
#include "engine_core.hpp"

namespace hybrid::strategy {

template <class D, class... P> class engine {
    using comp = composition<D, P...>; // its rules are checked by the planner
    using policies = std::tuple<P...>;

public:
    /// Whether some policy brings its check into the SAT search.
    static constexpr bool interleaves = (strategy::interleaves<P, check_context> || ...);
    /// Whether some policy prepares before the search.
    static constexpr bool prepares = (strategy::prepares<P, check_context> || ...);
    /// Whether total assignments are post-checked.
    static constexpr bool vets_candidates = (strategy::vets<P, check_context> || ...);
    using core_type = engine_core<D, interleaves, vets_candidates>;
    using propagator_type = typename core_type::propagator_type;
    using solver_type = typename core_type::solver_type;

    engine(const typename D::instance& in, const model::ground_problem& g, const solve_options& opt)
        : core_(in, g, opt, hooks()) {}
    engine(const engine&) = delete;
    engine& operator=(const engine&) = delete;

    solve_result run(int makespan) { return core_.run(makespan); }
    /// The formula at a makespan with what the policies add before the search
    /// (Pre's constraints) and the goal (for --dimacs).
    encode::clause_buffer formula(int n) { return core_.formula(n); }
    const solve_options& options() const { return core_.options(); }

private:
    template <class Q> static check_context context_of(engine_services& s) {
        return check_context(s, static_cast<std::int32_t>(comp::template index<Q>()));
    }

    /// Calls f(q, ctx) on each policy q behind p, with q's context.
    template <class F> static void each(void* p, engine_services& s, F&& f) {
        std::apply([&](auto&... q) { (f(q, context_of<std::remove_reference_t<decltype(q)>>(s)), ...); },
                   *static_cast<policies*>(p));
    }
    static void prepare_all(void* p, engine_services& s) {
        each(p, s, []<class Q>(Q& q, check_context ctx) {
            if constexpr (strategy::prepares<Q, check_context>) q.prepare(ctx);
        });
    }
    static void interleave_all(void* p, engine_services& s) {
        each(p, s, []<class Q>(Q& q, check_context ctx) {
            if constexpr (strategy::interleaves<Q, check_context>) q.interleave(ctx);
        });
    }
    /// The strongest verdict of the policies on the current candidate.
    static verdict judge_all(void* p, engine_services& s) {
        verdict v = verdict::accept;
        each(p, s, [&]<class Q>(Q& q, check_context ctx) {
            if constexpr (strategy::vets<Q, check_context>) v = std::max(v, q.on_candidate(ctx));
        });
        return v;
    }

    composition_hooks hooks() {
        composition_hooks h;
        h.policies = &policies_;
        if constexpr (prepares) h.prepare = &prepare_all;
        if constexpr (interleaves) h.interleave = &interleave_all;
        if constexpr (vets_candidates) h.judge = &judge_all;
        h.names = comp::names.data();
        h.choices = comp::choices.data();
        return h;
    }

    [[no_unique_address]] policies policies_; // before core_, which holds their address
    core_type core_;
};

} // namespace hybrid::strategy
