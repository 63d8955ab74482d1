#pragma once
// hybrid::planner<Domain, Policies...> — one specialised planner per
// composition of strategy policies:
//
//     using planner = hybrid::planner<legged::domain,
//                                     hybrid::Pre<legged::leg_reach>,
//                                     hybrid::Interleaved<legged::balance>>;
//     auto result = planner{instance}.solve({.mode = hybrid::mode::all, .max_plans = 10000});
//
// The domain is lowered once, at construction. The composition is checked at
// compile time (one sentence per mistake, strategy/composition.hpp) and fixed
// as a table of constants; each solve runs the search of strategy/engine.hpp,
// which is compiled once per domain, so that many compositions stay cheap to
// build (hybrid-plan instantiates 8^k of them, dispatch.hpp).
#include <ostream>

#include "encode/encoder.hpp"
#include "model/lower.hpp"
#include "model/validate.hpp"
#include "sat/dimacs.hpp"
#include "strategy/composition.hpp"
#include "strategy/engine.hpp"
#include "strategy/options.hpp"

namespace hybrid {

template <class D, class... Policies> class planner {
    static_assert(check_domain<D>());
    using composition = strategy::composition<D, Policies...>;

public:
    using domain = D;
    using instance_type = typename D::instance;

    explicit planner(const instance_type& in) : in_(in), ground_(model::lower<D>(in)) {}

    /// The strategy each check of the domain gets in this planner.
    static strategy::strategy_table strategies() {
        strategy::strategy_table t;
        t.kinds.assign(composition::kinds.begin(), composition::kinds.end());
        t.lookahead.assign(composition::lookaheads.begin(), composition::lookaheads.end());
        t.mode = composition::mode;
        return t;
    }

    solve_result solve(const solve_options& opt = {}) const {
        strategy::engine<D> e(in_, ground_, strategies(), opt);
        return e.run(makespan(opt));
    }

    /// The CNF of the problem at the makespan: encoding, Pre's constraints, goal.
    void write_dimacs(std::ostream& out, const solve_options& opt = {}) const {
        strategy::engine<D> e(in_, ground_, strategies(), opt);
        auto buf = e.formula(makespan(opt));
        sat::write_dimacs(out, sat::cnf{buf.num_vars, buf.clauses()});
    }

    /// Why p is not a feasible plan, or nullopt (the independent validator).
    std::optional<std::string> validate(const plan& p, bool with_checks = true) const {
        return model::validate<D>(in_, ground_, p, with_checks);
    }

    const model::ground_problem& problem() const { return ground_; }
    const instance_type& instance() const { return in_; }

private:
    int makespan(const solve_options& opt) const {
        if (opt.makespan >= 0) return opt.makespan;
        if constexpr (requires { in_.horizon; })
            return static_cast<int>(in_.horizon);
        else
            throw usage_error("no makespan: set solve_options::makespan (the instance has no horizon)");
    }

    instance_type in_;
    model::ground_problem ground_;
};

} // namespace hybrid
