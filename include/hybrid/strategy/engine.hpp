#pragma once
// The search loop that every composition of policies runs. The strategy of
// each check arrives as a table fixed at compile time by the planner
// (planner.hpp); the solver type — with or without the Interleaved propagator —
// is chosen at compile time too, so a composition without Interleaved checks
// runs the plain CDCL search.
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

/// The strategy of each check kind, as the planner composed it.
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

template <class D, bool WithPropagator> class engine {
    using clock = std::chrono::steady_clock;
    using propagator_type = check_propagator<D>;
    using solver_type = sat::solver<std::conditional_t<WithPropagator, propagator_type, void>>;

public:
    engine(const typename D::instance& in, const model::ground_problem& g, strategy_table table,
           const solve_options& opt)
        : in_(&in), g_(&g), table_(std::move(table)), opt_(opt), start_(clock::now()), cache_(in, g, stats_) {
        for (std::size_t k = 0; k < g.check_names.size(); ++k)
            stats_.checks.push_back({g.check_names[k], strategy_name(static_cast<int>(table_.kinds[k])), 0, 0, 0, 0});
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
        prepare_pre();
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
            if (table_.kinds[g_->checks[c].kind] != strategy_kind::pre) continue;
            check_limits();
            auto table = precompute_table<D>(*in_, *g_, cache_, c, opt_.pre_limit);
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
        for (const auto& ng : nogoods_) add_nogood(s, enc, ng, t);
    }

    template <class Sink> void add_nogood(Sink& s, const encode::encoder& enc, const nogood& ng, int t) {
        const auto& gc = g_->checks[ng.check];
        std::vector<sat::lit> c;
        for (auto g : gc.guards) c.push_back(~enc.state_lit(t, g));
        for (std::size_t i = 0; i < gc.inputs.size(); ++i)
            c.push_back(~enc.state_lit(t, detail::input_literal(gc.inputs[i], ng.values[i], true)));
        s.add_clause(c);
    }

    /// A fresh solver and encoding up to makespan n, with everything learnt so
    /// far that must survive: Pre clauses, nogoods, blocks of feasible plans.
    void build(int n) {
        auto t0 = clock::now();
        if constexpr (WithPropagator) {
            propagator_ = std::make_unique<propagator_type>(*g_, cache_, interleaved_mask(), table_.lookahead);
            solver_ = std::make_unique<solver_type>(*propagator_);
        } else {
            solver_ = std::make_unique<solver_type>();
        }
        encoder_ = std::make_unique<encode::encoder>(*g_);
        states_ = 0;
        grow(n);
        for (const auto& p : found_) block(p, n);
        stats_.encode_seconds += std::chrono::duration<double>(clock::now() - t0).count();
    }

    void grow(int n) {
        for (int t = states_; t <= n; ++t) {
            encoder_->extend_to(*solver_, t);
            add_state_constraints(*solver_, *encoder_, t);
            if constexpr (WithPropagator) propagator_->add_state(*solver_, *encoder_, t);
        }
        states_ = std::max(states_, n + 1);
        if (incremental_)
            activation_ = encoder_->goal_activation(*solver_, n);
        else if (!goal_added_) {
            encoder_->add_goal(*solver_, n);
            goal_added_ = true;
        }
    }

    std::vector<char> interleaved_mask() const {
        std::vector<char> m;
        for (auto k : table_.kinds) m.push_back(k == strategy_kind::interleaved);
        return m;
    }

    void block(const plan& p, int n) {
        (void)n;
        auto c = encoder_->blocking_clause(*solver_, p);
        if (incremental_) c.push_back(~activation_);
        solver_->add_clause(c);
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
        auto r = solver_->solve(assumptions);
        const auto& after = solver_->stats();
        stats_.decisions += after.decisions - before.decisions;
        stats_.conflicts += after.conflicts - before.conflicts;
        stats_.propagations += after.propagations - before.propagations;
        if (r == sat::result::unknown) throw limit_reached{};
        return r;
    }

    /// Post-checks (Filter, Replan) on the candidate's history; returns whether
    /// it is feasible and collects the failing Replan inputs.
    bool post_check(int n, std::vector<nogood>& failing, std::vector<refutation>& why) {
        if (!table_.has(strategy_kind::filter) && !table_.has(strategy_kind::replan)) return true;
        const bool any_replan = table_.has(strategy_kind::replan);
        bool feasible = true;
        std::vector<int> values;
        auto holds = [&](sat::var v) { return solver_->model_value(v) == sat::lbool::true_; };
        for (int t = 0; t <= n; ++t) {
            for (std::int32_t c = 0; c < static_cast<std::int32_t>(g_->checks.size()); ++c) {
                const auto& gc = g_->checks[c];
                auto kind = table_.kinds[gc.kind];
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
                feasible = false;
                if (opt_.on_refuted) why.push_back({c, t, values});
                if (kind == strategy_kind::replan) failing.push_back({c, values});
                if (!any_replan) return false;  // Filter needs one failure only
            }
        }
        return feasible;
    }

    void search(int makespan, solve_result& out) {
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
                if (solve_once() == sat::result::unsat) break;
                plan p = encoder_->extract([&](sat::var v) { return solver_->model_value(v) == sat::lbool::true_; }, n);
                std::vector<nogood> failing;
                std::vector<refutation> why;
                if (post_check(n, failing, why)) {
                    ++stats_.plans;
                    if (stats_.time_first < 0) stats_.time_first = elapsed();
                    if (opt_.on_plan) opt_.on_plan(p);
                    if (opt_.keep_plans) out.plans.push_back(p);
                    if (opt_.mode == mode::first || stats_.plans >= opt_.max_plans) return;
                    if (table_.mode != replan_mode::incremental && table_.has(strategy_kind::replan)) found_.push_back(p);
                    block(p, n);
                    continue;
                }
                ++stats_.infeasible_all;
                if (stats_.plans == 0) ++stats_.infeasible_first;
                if (opt_.on_refuted) opt_.on_refuted(p, why);
                std::size_t before = nogoods_.size();
                for (auto& ng : failing)
                    if (known_.insert(ng).second) nogoods_.push_back(ng);
                if (failing.empty()) {  // refuted by Filter only
                    block(p, n);
                    continue;
                }
                stats_.checks[g_->checks[failing.front().check].kind].nogoods += nogoods_.size() - before;
                if (table_.mode == replan_mode::incremental) {
                    for (std::size_t k = before; k < nogoods_.size(); ++k)
                        for (int t = 0; t < states_; ++t) add_nogood(*solver_, *encoder_, nogoods_[k], t);
                } else if (table_.mode == replan_mode::batch && ++refuted_in_batch < opt_.batch) {
                    block(p, n);  // collect more refutations before restarting
                } else {
                    refuted_in_batch = 0;
                    ++stats_.restarts;
                    goal_added_ = false;
                    build(n);
                }
            }
            if (stats_.plans > 0) return;  // the smallest makespan (incremental) is done
            if (table_.mode == replan_mode::batch && refuted_in_batch > 0) {
                // Unsat may be due to the batch's temporary blocks: restart without them.
                refuted_in_batch = 0;
                ++stats_.restarts;
                goal_added_ = false;
                build(n);
                --n;
                continue;
            }
        }
    }

    void finish(solve_result& out) {
        stats_.time_all = elapsed();
        stats_.feasible_pct =
            stats_.plans + stats_.infeasible_all ? 100.0 * stats_.plans / (stats_.plans + stats_.infeasible_all) : 0;
        stats_.peak_rss_mb = peak_rss_mb();
        if (solver_) {
            stats_.variables = static_cast<std::uint64_t>(solver_->num_vars());
            stats_.clauses = solver_->num_clauses();
        }
        for (auto& c : stats_.checks)
            if (c.strategy == std::string("int")) c.nogoods = propagator_nogoods();
        out.stats = std::move(stats_);
    }

    std::uint64_t propagator_nogoods() const {
        if constexpr (WithPropagator) return propagator_ ? propagator_->nogoods() : 0;
        return 0;
    }

    const typename D::instance* in_;
    const model::ground_problem* g_;
    strategy_table table_;
    solve_options opt_;
    clock::time_point start_;
    statistics stats_;
    check_cache<D> cache_;
    bool pre_ready_ = false, incremental_ = false, goal_added_ = false;
    std::vector<std::vector<std::vector<model::literal>>> pre_clauses_;
    std::unique_ptr<propagator_type> propagator_;
    std::unique_ptr<solver_type> solver_;
    std::unique_ptr<encode::encoder> encoder_;
    int states_ = 0;
    sat::lit activation_ = sat::no_lit;
    std::vector<plan> found_;
    std::vector<nogood> nogoods_;
    std::set<nogood> known_;
};

} // namespace hybrid::strategy
