#pragma once
// The search loop that every composition of policies runs. The strategy of
// each check arrives as a table fixed at compile time by the planner
// (planner.hpp). The solver carries the check propagator (interleaved.hpp):
// it runs the Interleaved checks, and it hands every total assignment to this
// loop, which post-checks and records it and blocks it with a clause inside the
// same search (enumeration without restarts; the solver backjumps from the
// blocking clause like from any conflict). Only Replan's restart and batch
// modes leave the search, since starting afresh is what they mean.
//
//   Pre          precompute, support clauses in every state      (pre.hpp)
//   Interleaved  propagator, nogoods during search                (interleaved.hpp)
//   Filter       post-check each candidate, block it if it fails
//   Replan       post-check, forbid the failing inputs in every state, search
//                again: restart / incremental / batch of k candidates
#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <vector>

#include "../encode/encoder.hpp"
#include "../model/ground.hpp"
#include "../sat/solver.hpp"
#include "check_cache.hpp"
#include "interleaved.hpp"
#include "options.hpp"
#include "policies.hpp"
#include "pre.hpp"

namespace hybrid::strategy {

/// The strategy of each check kind as data: what a planner's composition
/// describes (planner::strategies()), and what tools print.
struct strategy_table {
    std::vector<strategy_kind> kinds;
    std::vector<char> lookahead;
    replan_mode mode = replan_mode::restart;
    bool has(strategy_kind k) const {
        for (auto x : kinds)
            if (x == k) return true;
        return false;
    }
};

/// The search loop, compiled once per domain; a planner hands it its
/// composition as a table of constants (planner.hpp).
template <class D> class engine {
    using clock = std::chrono::steady_clock;
    using propagator_type = check_propagator<D>;
    using solver_type = sat::solver<propagator_type>;

public:
    engine(const typename D::instance& in, const model::ground_problem& g, strategy_table strategies,
           const solve_options& opt)
        : in_(&in), g_(&g), strat_(std::move(strategies)), opt_(opt), start_(clock::now()), cache_(in, g, stats_) {
        for (std::size_t k = 0; k < g.check_names.size(); ++k)
            stats_.checks.push_back({g.check_names[k], strategy_name(static_cast<int>(strat_.kinds[k])), 0, 0, 0, 0});
    }

    solve_result run(int makespan) {
        solve_result out;
        try {
            search(makespan, out);
        } catch (const limit_reached&) {
            stats_.timed_out = true;
        }
        finish(out);
        return out;
    }

    /// The formula at a makespan with Pre's constraints and the goal (for --dimacs).
    encode::clause_buffer formula(int n) {
        encode::clause_buffer buf;
        try {
            prepare_pre();
        } catch (const limit_reached&) {
            throw usage_error("the time limit ran out while Pre's checks were precomputed for the formula");
        }
        encode::encoder enc(*g_);
        for (int t = 0; t <= n; ++t) {
            enc.extend_to(buf, t);
            add_state_constraints(buf, enc, t);
        }
        enc.add_goal(buf, n);
        return buf;
    }

private:
    struct limit_reached {};
    struct nogood {
        std::int32_t check;
        std::vector<int> values;
        auto operator<=>(const nogood&) const = default;
    };
    /// What a total assignment led to, when the search stopped on it.
    enum class outcome { none, done, block_between_solves, rebuild };

    double elapsed() const { return std::chrono::duration<double>(clock::now() - start_).count(); }
    void check_limits() const {
        if (opt_.timeout > 0 && elapsed() >= opt_.timeout) throw limit_reached{};
        if (opt_.interrupt && opt_.interrupt->load(std::memory_order_relaxed)) throw limit_reached{};
    }

    void prepare_pre() {
        if (pre_ready_) return;
        pre_ready_ = true;
        auto t0 = clock::now();
        pre_clauses_.resize(g_->checks.size());
        for (std::int32_t c = 0; c < static_cast<std::int32_t>(g_->checks.size()); ++c) {
            if (strat_.kinds[g_->checks[c].kind] != strategy_kind::pre) continue;
            check_limits();
            auto table = precompute_table<D>(*in_, *g_, cache_, c, opt_.pre_limit, [this] { check_limits(); });
            pre_clauses_[c] = support_clauses(g_->checks[c], table);
        }
        stats_.precompute_seconds += std::chrono::duration<double>(clock::now() - t0).count();
    }

    /// Pre's clauses and Replan's nogoods on state t.
    template <class Sink> void add_state_constraints(Sink& s, const encode::encoder& enc, int t) {
        std::vector<sat::lit> c;
        for (const auto& clauses : pre_clauses_)
            for (const auto& pc : clauses) {
                c.clear();
                for (auto l : pc) c.push_back(enc.state_lit(t, l));
                s.add_clause(c);
            }
        for (const auto& ng : nogoods_) s.add_clause(nogood_clause(enc, ng, t));
    }

    std::vector<sat::lit> nogood_clause(const encode::encoder& enc, const nogood& ng, int t) const {
        const auto& gc = g_->checks[ng.check];
        std::vector<sat::lit> c;
        for (auto g : gc.guards) c.push_back(~enc.state_lit(t, g));
        for (std::size_t i = 0; i < gc.inputs.size(); ++i)
            if (gc.relevant(i, ng.values))
                c.push_back(~enc.state_lit(t, detail::input_literal(gc.inputs[i], ng.values[i], true)));
        return c;
    }

    /// A fresh solver and encoding up to makespan n, with everything learnt so
    /// far that must survive: Pre clauses, nogoods, blocks of feasible plans.
    void build(int n) {
        auto t0 = clock::now();
        std::vector<char> interleaved, lookahead;
        for (std::size_t k = 0; k < g_->check_names.size(); ++k) {
            interleaved.push_back(strat_.kinds[k] == strategy_kind::interleaved);
            lookahead.push_back(strat_.lookahead[k]);
        }
        propagator_ = std::make_unique<propagator_type>(*g_, cache_, std::move(interleaved), std::move(lookahead));
        propagator_->on_total_assignment([this] { return consider_total_assignment(); });
        solver_ = std::make_unique<solver_type>(*propagator_);
        solver_->settings() = opt_.sat;
        encoder_ = std::make_unique<encode::encoder>(*g_);
        states_ = 0;
        goal_added_ = false;
        grow(n);
        for (const auto& p : found_) block(p);
        for (const auto& p : filtered_) block(p);
        stats_.encode_seconds += std::chrono::duration<double>(clock::now() - t0).count();
    }

    void grow(int n) {
        for (int t = states_; t <= n; ++t) {
            encoder_->extend_to(*solver_, t);
            add_state_constraints(*solver_, *encoder_, t);
            propagator_->add_state(*solver_, *encoder_, t);
        }
        states_ = std::max(states_, n + 1);
        horizon_ = n;
        if (incremental_)
            activation_ = encoder_->goal_activation(*solver_, n);
        else if (!goal_added_) {
            encoder_->add_goal(*solver_, n);
            goal_added_ = true;
        }
    }

    void block(const plan& p) {
        auto c = encoder_->blocking_clause(*solver_, p);
        if (incremental_) c.push_back(~activation_);
        solver_->add_clause(c);
    }

    /// Blocks p inside the running search; false when that needs new variables.
    bool block_in_search(const plan& p) {
        auto c = encoder_->blocking_clause_if_ready(p);
        if (!c) return false;
        if (incremental_) c->push_back(~activation_);
        solver_->add_clause_during_search(*c, sat::clause_kind::permanent);
        return true;
    }

    sat::result solve_once() {
        check_limits();
        auto& cfg = solver_->settings();
        cfg.time_limit = opt_.timeout > 0 ? std::max(1e-3, opt_.timeout - elapsed()) : 0;
        cfg.interrupt = opt_.interrupt;
        ++stats_.solves;
        std::vector<sat::lit> assumptions;
        if (incremental_) assumptions.push_back(activation_);
        auto before = solver_->stats();
        outcome_ = outcome::none;
        auto r = solver_->solve(assumptions);
        const auto& after = solver_->stats();
        stats_.decisions += after.decisions - before.decisions;
        stats_.conflicts += after.conflicts - before.conflicts;
        stats_.propagations += after.propagations - before.propagations;
        if (r == sat::result::unknown) throw limit_reached{};
        return r;
    }

    bool holds(sat::var v) const { return solver_->value(v) == sat::lbool::true_; }

    /// Post-checks (Filter, Replan) on the current assignment's history; returns
    /// whether it is feasible and collects the failing Replan inputs.
    bool post_check(std::vector<nogood>& failing, std::vector<refutation>& why) {
        if (!strat_.has(strategy_kind::filter) && !strat_.has(strategy_kind::replan)) return true;
        const bool any_replan = strat_.has(strategy_kind::replan);
        bool feasible = true;
        std::vector<int> values;
        for (int t = 0; t <= horizon_; ++t) {
            for (std::int32_t c = 0; c < static_cast<std::int32_t>(g_->checks.size()); ++c) {
                const auto& gc = g_->checks[c];
                auto kind = strat_.kinds[gc.kind];
                if (kind != strategy_kind::filter && kind != strategy_kind::replan) continue;
                bool applies = true;
                for (auto g : gc.guards) applies = applies && (holds(encoder_->state_var(t, g.index)) != g.negated);
                if (!applies) continue;
                values.clear();
                for (const auto& x : gc.inputs) {
                    if (x.size == 0) {
                        values.push_back(holds(encoder_->state_var(t, x.first)) ? 1 : 0);
                    } else {
                        int v = 0;
                        while (v < x.size && !holds(encoder_->state_var(t, x.first + v))) ++v;
                        values.push_back(v);
                    }
                }
                if (cache_.feasible(c, values)) continue;
                gc.canonicalize(values);
                feasible = false;
                if (opt_.on_refuted) why.push_back({c, t, values});
                if (kind == strategy_kind::replan) failing.push_back({c, values});
                if (!any_replan) return false;  // Filter needs one failure only
            }
        }
        return feasible;
    }

    /// The propagator's question on a total assignment that passed the
    /// interleaved checks: true stops the search there (outcome_ says why),
    /// false goes on after the clause added here.
    bool consider_total_assignment() {
        if (opt_.timeout > 0 && elapsed() >= opt_.timeout) throw_later_ = true;
        plan p = encoder_->extract([&](sat::var v) { return holds(v); }, horizon_);
        std::vector<nogood> failing;
        std::vector<refutation> why;
        if (post_check(failing, why)) {
            ++stats_.plans;
            if (stats_.time_first < 0) stats_.time_first = elapsed();
            if (opt_.on_plan) opt_.on_plan(p);
            if (opt_.mode == mode::first || stats_.plans >= opt_.max_plans || throw_later_) {
                if (opt_.keep_plans) plans_->push_back(std::move(p));
                outcome_ = outcome::done;
                return true;
            }
            if (restarts_with_replan()) found_.push_back(p);
            bool in_search = block_in_search(p);
            pending_ = std::move(p);
            if (opt_.keep_plans) plans_->push_back(pending_);
            if (in_search) return false;
            outcome_ = outcome::block_between_solves;
            return true;
        }
        ++stats_.infeasible_all;
        if (stats_.plans == 0) ++stats_.infeasible_first;
        if (opt_.on_refuted) opt_.on_refuted(p, why);
        std::size_t before = nogoods_.size();
        for (auto& ng : failing)
            if (known_.insert(ng).second) nogoods_.push_back(ng);
        if (!failing.empty()) stats_.checks[g_->checks[failing.front().check].kind].nogoods += nogoods_.size() - before;
        if (throw_later_) {
            outcome_ = outcome::done;
            return true;
        }
        if (failing.empty() && restarts_with_replan()) filtered_.push_back(p);  // stays discarded across restarts
        if (failing.empty() || strat_.mode == replan_mode::incremental) {
            // Filter: block the candidate; Replan incremental: forbid the inputs in every state.
            if (failing.empty() ? block_in_search(p) : true) {
                for (std::size_t k = before; k < nogoods_.size(); ++k)
                    for (int t = 0; t < states_; ++t)
                        solver_->add_clause_during_search(nogood_clause(*encoder_, nogoods_[k], t),
                                                          sat::clause_kind::permanent);
                return false;
            }
            pending_ = std::move(p);
            outcome_ = outcome::block_between_solves;
            return true;
        }
        pending_ = std::move(p);
        outcome_ = outcome::rebuild;
        return true;
    }

    bool restarts_with_replan() const {
        return strat_.has(strategy_kind::replan) && strat_.mode != replan_mode::incremental;
    }

    void search(int makespan, solve_result& out) {
        plans_ = &out.plans;
        incremental_ = opt_.incremental_max >= 0;
        prepare_pre();
        int first_n = incremental_ ? 0 : makespan;
        int last_n = incremental_ ? opt_.incremental_max : makespan;
        build(first_n);
        for (int n = first_n; n <= last_n; ++n) {
            if (n > first_n) grow(n);
            stats_.horizon = n;
            int refuted_in_batch = 0;
            while (true) {
                if (solve_once() == sat::result::unsat) {
                    if (refuted_in_batch == 0) break;
                    // Unsat may come from the batch's temporary blocks: start again without them.
                    refuted_in_batch = 0;
                    ++stats_.restarts;
                    build(n);
                    continue;
                }
                if (throw_later_) throw limit_reached{};
                if (outcome_ == outcome::done) return;
                if (outcome_ == outcome::block_between_solves) {
                    block(pending_);
                } else if (strat_.mode == replan_mode::batch && ++refuted_in_batch < opt_.batch) {
                    block(pending_);  // collect more refutations before restarting
                } else {
                    refuted_in_batch = 0;
                    ++stats_.restarts;
                    build(n);
                }
            }
            if (stats_.plans > 0) return;  // the smallest makespan (incremental) is done
        }
    }

    void finish(solve_result& out) {
        stats_.time_all = elapsed();
        stats_.feasible_pct =
            stats_.plans + stats_.infeasible_all ? 100.0 * stats_.plans / (stats_.plans + stats_.infeasible_all) : 0;
        if (solver_) {
            stats_.variables = static_cast<std::uint64_t>(solver_->num_vars());
            stats_.clauses = solver_->num_clauses();
        }
        if (propagator_)
            for (std::size_t k = 0; k < stats_.checks.size(); ++k)
                if (strat_.kinds[k] == strategy_kind::interleaved) stats_.checks[k].nogoods += propagator_->nogoods(k);
        out.stats = std::move(stats_);
    }

    const typename D::instance* in_;
    const model::ground_problem* g_;
    strategy_table strat_;
    solve_options opt_;
    clock::time_point start_;
    statistics stats_;
    check_cache<D> cache_;
    bool pre_ready_ = false, incremental_ = false, goal_added_ = false, throw_later_ = false;
    std::vector<std::vector<std::vector<model::literal>>> pre_clauses_;
    std::unique_ptr<propagator_type> propagator_;
    std::unique_ptr<solver_type> solver_;
    std::unique_ptr<encode::encoder> encoder_;
    int states_ = 0, horizon_ = 0;
    sat::lit activation_ = sat::no_lit;
    std::vector<plan>* plans_ = nullptr;
    std::vector<plan> found_, filtered_;  // blocks a restart must keep: feasible plans, Filter's refutations
    plan pending_;
    outcome outcome_ = outcome::none;
    std::vector<nogood> nogoods_;
    std::set<nogood> known_;
};

} // namespace hybrid::strategy
