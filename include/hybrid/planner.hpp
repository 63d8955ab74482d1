#pragma once
// hybrid::planner<Domain, [Search,] Policies...> — one specialised planner per
// composition of strategy policies:
//
//     using planner = hybrid::planner<legged::domain,
//                                     hybrid::Pre<legged::leg_reach>,
//                                     hybrid::Interleaved<legged::balance>>;
//     auto result = planner{instance}.solve({.mode = hybrid::mode::all, .max_plans = 10000});
//
// The domain is lowered once, at construction. The composition is checked at
// compile time (one sentence per mistake, strategy/composition.hpp); each solve
// runs the search template's engine for exactly these policies (the SAT search,
// search/sat.hpp, unless a search template is given first), which calls the
// hooks the policies have and nothing else (strategy/engine.hpp).
#include <optional>
#include <ostream>
#include <string>

#include "model/lower.hpp"
#include "model/validate.hpp"
#include "sat/dimacs.hpp"
#include "search/kind.hpp"
#include "search/sat.hpp"
#include "strategy/composition.hpp"
#include "strategy/options.hpp"

namespace hybrid {

namespace detail {
template <class First, class... Rest> struct split_search {
    using search = hybrid::search::sat;
    template <class D> using composition = strategy::composition<D, First, Rest...>;
    template <class D> using engine = typename search::template engine<D, First, Rest...>;
};
template <class First, class... Rest>
    requires search::search_template<First>
struct split_search<First, Rest...> {
    using search = First;
    template <class D> using composition = strategy::composition<D, Rest...>;
    template <class D> using engine = typename search::template engine<D, Rest...>;
};
template <class... A> struct search_of : split_search<A...> {};
template <> struct search_of<> {
    using search = hybrid::search::sat;
    template <class D> using composition = strategy::composition<D>;
    template <class D> using engine = typename search::template engine<D>;
};
} // namespace detail

template <class D, class... Args> class planner {
    static_assert(check_domain<D>());
    using split = detail::search_of<Args...>;
    using composition = typename split::template composition<D>;
    static_assert(sizeof(composition) > 0); // instantiating the composition checks its rules, each a sentence

public:
    using domain = D;
    using instance_type = typename D::instance;
    using search_type = typename split::search;
    /// The engine each solve runs: what this composition compiles to.
    using engine_type = typename split::template engine<D>;

    explicit planner(const instance_type& in) : in_(in), ground_(model::lower<D>(in)) {}

    /// The strategy each check of the domain gets in this planner.
    static strategy::strategy_table strategies() { return composition::table(); }

    solve_result solve(const solve_options& opt = {}) const {
        if constexpr (composition::valid) { // otherwise the composition's own message is the one error
            engine_type e(in_, ground_, opt);
            return e.run(makespan(opt));
        } else {
            return {};
        }
    }

    /// The CNF of the problem at the makespan: encoding, Pre's constraints, goal.
    void write_dimacs(std::ostream& out, const solve_options& opt = {}) const requires requires(engine_type& e) {
        e.formula(0);
    }
    {
        engine_type e(in_, ground_, opt);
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
