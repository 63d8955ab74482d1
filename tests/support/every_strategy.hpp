#pragma once
// Every strategy, given to all checks of a domain at once, through the planner's
// public API (hybrid::planner<D, Policy<C>...>), each run's plans compared with
// the breadth-first count (model/explore.hpp) and checked by the validator.
#include <cstdint>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <hybrid/model/evaluate.hpp>
#include <hybrid/model/explore.hpp>
#include <hybrid/plan.hpp>

namespace test_support {

template <class C> using interleaved_la = hybrid::Interleaved<C, hybrid::lookahead::on>;
template <class C> using replan_incremental = hybrid::Replan<C, hybrid::replan_mode::incremental>;
template <class C> using replan_batch = hybrid::Replan<C, hybrid::replan_mode::batch>;
template <class C> using replan_restart = hybrid::Replan<C>;
template <class C> using interleaved = hybrid::Interleaved<C>;

/// One strategy's ALL run: the plans as canonical text, the validator's objections.
struct strategy_run {
    std::string strategy;
    std::vector<std::string> plans;
    std::vector<std::string> invalid; ///< "plan: reason" for each plan the validator refuses
    hybrid::statistics stats;
    std::set<std::string> plan_set() const { return {plans.begin(), plans.end()}; }
};

template <class P>
strategy_run run_planner(const std::string& name, const typename P::instance_type& in,
                         const hybrid::solve_options& opt) {
    P planner(in);
    auto r = planner.solve(opt);
    strategy_run out{name, {}, {}, r.stats};
    const bool checked = name != "none";
    for (const auto& p : r.plans) {
        out.plans.push_back(hybrid::canonical(planner.problem(), p));
        if (hybrid::parse_plan(planner.problem(), out.plans.back(), static_cast<int>(p.steps.size())) != p)
            out.invalid.push_back(out.plans.back() + ": canonical text does not read back");
        if (auto why = planner.validate(p, checked)) out.invalid.push_back(out.plans.back() + ": " + *why);
    }
    return out;
}

namespace detail {
template <class D, class... C>
std::vector<strategy_run> every_strategy(const typename D::instance& in, const hybrid::solve_options& opt,
                                         hybrid::list<C...>*) {
    return {run_planner<hybrid::planner<D>>("none", in, opt),
            run_planner<hybrid::planner<D, hybrid::Pre<C>...>>("pre", in, opt),
            run_planner<hybrid::planner<D, interleaved<C>...>>("int", in, opt),
            run_planner<hybrid::planner<D, interleaved_la<C>...>>("int-la", in, opt),
            run_planner<hybrid::planner<D, hybrid::Filter<C>...>>("filt", in, opt),
            run_planner<hybrid::planner<D, replan_restart<C>...>>("repl", in, opt),
            run_planner<hybrid::planner<D, replan_incremental<C>...>>("repl-inc", in, opt),
            run_planner<hybrid::planner<D, replan_batch<C>...>>("repl-batch", in, opt)};
}
} // namespace detail

/// The eight strategies (none, pre, int, int-la, filt, repl, repl-inc, repl-batch) on every check.
template <class D>
std::vector<strategy_run> every_strategy(const typename D::instance& in, const hybrid::solve_options& opt) {
    return detail::every_strategy<D>(in, opt, static_cast<typename D::checks*>(nullptr));
}

/// Whether every check that applies to s passes (the breadth-first count's filter).
template <class D>
std::function<bool(const hybrid::model::state&)> passes_checks(const typename D::instance& in,
                                                               const hybrid::model::ground_problem& g) {
    return [&in, &g](const hybrid::model::state& s) {
        std::vector<int> v;
        for (const auto& c : g.checks) {
            if (!hybrid::model::applies(c, s)) continue;
            hybrid::model::read_inputs(c, s, v);
            if (!hybrid::model::evaluate_check<D>(in, c.kind, c.object, v)) return false;
        }
        return true;
    };
}

/// ALL with every strategy: each run's plans distinct and valid, its count the
/// breadth-first one (candidates for none, feasible plans otherwise), one
/// feasible set for all checked runs. Returns {feasible, candidates}.
template <class D>
std::pair<std::uint64_t, std::uint64_t> check_every_strategy(const typename D::instance& in, int makespan) {
    const auto g = hybrid::model::lower<D>(in);
    const std::uint64_t candidates = hybrid::model::count_plans(g, makespan);
    const std::uint64_t feasible = hybrid::model::count_plans(g, makespan, passes_checks<D>(in, g));
    hybrid::solve_options opt{.mode = hybrid::mode::all, .max_plans = 1u << 20, .makespan = makespan};
    std::set<std::string> feasible_set;
    bool first = true;
    for (const auto& r : every_strategy<D>(in, opt)) {
        CAPTURE(r.strategy, makespan);
        for (const auto& why : r.invalid) UNSCOPED_INFO(why);
        CHECK(r.invalid.empty());
        CHECK(r.plan_set().size() == r.plans.size());
        CHECK(r.stats.plans == r.plans.size());
        CHECK(r.plans.size() == (r.strategy == "none" ? candidates : feasible));
        if (r.strategy == "none") continue;
        if (first)
            feasible_set = r.plan_set(), first = false;
        else
            CHECK(r.plan_set() == feasible_set);
    }
    return {feasible, candidates};
}

} // namespace test_support
