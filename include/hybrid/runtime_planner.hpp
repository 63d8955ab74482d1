#pragma once
// A planner whose strategies are chosen at run time, behind a virtual
// interface: no compile-time composition, no 8^k instantiations. It runs the
// same search as planner<Domain, Policies...>; bench/dispatch/ measures the two
// side by side to show that composing at compile time costs nothing at run time.
#include <memory>
#include <vector>

#include "model/lower.hpp"
#include "model/validate.hpp"
#include "strategy/engine.hpp"
#include "strategy/spec.hpp"

namespace hybrid {

template <class D> class any_planner {
public:
    virtual ~any_planner() = default;
    virtual solve_result solve(const solve_options& opt = {}) const = 0;
    virtual const model::ground_problem& problem() const = 0;
};

namespace detail {
template <class D> class runtime_planner final : public any_planner<D> {
public:
    runtime_planner(const typename D::instance& in, strategy::strategy_table t)
        : in_(in), ground_(model::lower<D>(in)), table_(std::move(t)) {}
    solve_result solve(const solve_options& opt) const override {
        strategy::engine<D> e(in_, ground_, table_, opt);
        return e.run(opt.makespan >= 0 ? opt.makespan : static_cast<int>(in_.horizon));
    }
    const model::ground_problem& problem() const override { return ground_; }

private:
    typename D::instance in_;
    model::ground_problem ground_;
    strategy::strategy_table table_;
};
} // namespace detail

/// A planner for the choices (one per check of D, e.g. from parse_strategy_spec).
template <class D>
std::unique_ptr<any_planner<D>> make_runtime_planner(const typename D::instance& in,
                                                     const std::vector<strategy_choice>& choices) {
    if (choices.size() != size_v<typename D::checks>)
        throw usage_error("make_runtime_planner: one strategy choice per check of the domain is needed");
    strategy::strategy_table t;
    for (const auto& c : choices) {
        t.kinds.push_back(c.kind);
        t.lookahead.push_back(c.lookahead);
        if (c.kind == strategy_kind::replan) t.mode = c.mode;
    }
    return std::make_unique<detail::runtime_planner<D>>(in, std::move(t));
}

} // namespace hybrid
