#pragma once
// hybrid::sat::solver — a CDCL search template over plain integer literals.
//
//     hybrid::sat::solver<> s;
//     using hybrid::sat::lit;
//     const auto x = s.new_var(), y = s.new_var();
//     s.add_clause({lit::positive(x), lit::positive(y)});
//     s.add_clause({lit::negative(x)});
//     if (s.solve() == hybrid::sat::result::sat) assert(s.model_value(y) == hybrid::sat::lbool::true_);
//
// The algorithms are the classic ones: two watched literals with blockers (Chaff; MiniSat
// 2.2), first-UIP learning with recursive minimisation (MiniSat), EVSIDS with phase saving,
// Luby or Glucose restarts, LBD-tiered clause reduction (Glucose, Audemard & Simon 2009;
// CaDiCaL's three tiers), assumptions as the first decision levels (MiniSat), and an
// optional compile-time propagator (propagator.hpp).
//
// This header is the table of contents: members are grouped by role, and each group
// names the header that implements it. The implementation headers are included at the end.
#include <algorithm>
#include <atomic>
#include <cassert>
#include <chrono>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <type_traits>
#include <vector>

#include "buffer.hpp"
#include "clause_arena.hpp"
#include "config.hpp"
#include "decision_groups.hpp"
#include "heap.hpp"
#include "propagator.hpp"
#include "statistics.hpp"
#include "types.hpp"
#include "watch.hpp"

namespace hybrid::sat {

namespace detail {
struct solver_internals; // white-box access for the unit tests (tests/sat/internals.hpp); no API promise
} // namespace detail

/// What a clause added during search may become: learnt clauses may be deleted by
/// reduction; permanent ones never are (they count as irredundant).
enum class clause_kind { learnt, permanent };

template <class Propagator = void> class solver {
    static_assert(std::is_void_v<Propagator> || propagator<Propagator>,
                  "hybrid::sat::solver<P>: P must be void or a non-const class type (see sat/propagator.hpp)");

    struct no_propagator {};
    using propagator_or_tag = std::conditional_t<std::is_void_v<Propagator>, no_propagator, Propagator>;

public:
    using propagator_type = Propagator;

    // --- construction ------------------------------------------------------------------------
    // (propagator_or_tag is Propagator; with Propagator = void it is a tag type, so that the
    // declaration stays well-formed and the requires-clause alone removes it.)
    solver(config settings = {}) requires std::is_void_v<Propagator> : config_(settings) { init(); }
    explicit solver(propagator_or_tag& p, config settings = {}) requires(!std::is_void_v<Propagator>)
        : propagator_(&p), config_(settings) {
        check_propagator_signatures();
        init();
    }

    // --- problem specification (propagate.hpp) ------------------------------------------------
    var new_var();            // a fresh variable, the next index
    void reserve_vars(var n); // make sure variables 0..n-1 exist
    /// Room for n variables in every per-variable array, allocated once (an encoding that
    /// knows its size spares the doubling copies and the page faults of their growth).
    void reserve_capacity(var n);
    var var_capacity() const { return static_cast<var>(vars_.capacity()); } // variables with room made
    var num_vars() const { return static_cast<var>(vars_.size()); }
    bool add_clause(std::span<const lit> literals); // between solves; false once the formula is unsat
    bool add_clause(std::initializer_list<lit> literals) {
        return add_clause(std::span<const lit>(literals.begin(), literals.size()));
    }
    std::size_t num_clauses() const { return irredundant_clauses_; } // irredundant clauses (units at level 0 excluded)

    // --- solving (search.hpp) -----------------------------------------------------------------
    result solve(std::span<const lit> assumptions = {});

    /// Takes the saved phases of `from` for the variables both have, and none of its
    /// clauses: a fresh solver of the same encoding then first tries the assignment
    /// `from` last had. Between solves (decide.hpp).
    template <class Q> void adopt_phases(const solver<Q>& from);
    /// Adds the learnt arena clauses of `from` with lbd <= max_lbd (over variables both
    /// have) as learnt clauses. Requires that this solver's formula implies `from`'s, as
    /// a fresh solver of a formula that only grew does. Between solves (decide.hpp).
    template <class Q> void adopt_learnts(const solver<Q>& from, unsigned max_lbd);
    /// Raises v's activity to at least `a` (a prior for the decision order). Between solves.
    void raise_activity(var v, double a);
    /// Decides the variables of `vars` before those of the activity order, after the groups
    /// added before (decision_groups.hpp: a step's actions, in time order). Between solves.
    void add_decision_group(std::span<const var> vars);

    // --- read state after a solve (search.hpp, assumptions.hpp) --------------------------------
    lbool model_value(var v) const { return static_cast<std::size_t>(v) < model_.size() ? model_[v] : lbool::undef; }
    lbool model_value(lit l) const { return l.negated() ? flip(model_value(l.variable())) : model_value(l.variable()); }
    const std::vector<lbool>& model() const { return model_; }             // one value per variable after sat
    const std::vector<lit>& failed_assumptions() const { return failed_; } // after unsat under assumptions
    bool okay() const { return okay_; }                                    // false once unsat without assumptions
    const statistics& stats() const { return stats_; }
    config& settings() { return config_; }

    // --- for a propagator: valid inside its callbacks and between solves (integrate.hpp) ------
    void observe(var v); // notify the propagator when v is assigned
    lbool value(lit l) const { return to_lbool_value(values_[l.code]); }
    lbool value(var v) const { return value(lit::positive(v)); }
    int level(var v) const { return vars_[v].level; }
    int decision_level() const { return static_cast<int>(trail_limits_.size()); }
    void add_clause_during_search(std::span<const lit> literals, clause_kind kind = clause_kind::learnt);

    // --- model enumeration (enumerate.hpp) ----------------------------------------------------
    // Every literal of a total assignment the search reaches is a decision or implied by the
    // decisions and the clauses, so the clause of the decisions' negations is false on that
    // assignment alone among the models: it blocks one model with no new variable.
    void decision_nogood(std::vector<lit>& out) const; // of the current assignment (inside check_model)
    const std::vector<lit>& model_nogood() const { return model_nogood_; } // of the model, after sat
    template <class OnModel>
    std::uint64_t enumerate(std::span<const var> projection, std::uint64_t limit, OnModel&& on_model,
                            std::span<const lit> assumptions = {});
    std::uint64_t count_models(std::span<const var> projection, std::uint64_t limit = 0);

private:
    template <class Q> friend class solver;
    friend struct detail::solver_internals;
    static constexpr bool is_plain = std::is_void_v<Propagator>;
    using propagator_pointer = std::conditional_t<is_plain, no_propagator, Propagator*>;
    static constexpr bool hook_assignment = detail::notifies_assignment<Propagator, solver>;
    static constexpr bool hook_new_level = detail::notifies_new_decision_level<Propagator, solver>;
    static constexpr bool hook_backtrack = detail::notifies_backtrack<Propagator, solver>;
    static constexpr bool hook_propagate = detail::propagates<Propagator, solver>;
    static constexpr bool hook_check_model = detail::checks_model<Propagator, solver>;
    static constexpr bool hook_clauses = hook_propagate || hook_check_model;
    static void check_propagator_signatures();
    void init() {
        reduce_interval_ = config_.reduce_first;
        next_reduce_ = config_.reduce_first;
    }

    static lbool to_lbool_value(std::int8_t v) { return v > 0 ? lbool::true_ : v < 0 ? lbool::false_ : lbool::undef; }
    std::int8_t value_code(std::uint32_t code) const { return values_[code]; }

    struct var_data {
        int level;            // decision level of the assignment
        std::uint32_t reason; // reason encoding of watch.hpp (none, binary, or a clause_ref)
    };

    // --- assignment and unit propagation (propagate.hpp) ---------------------------------------
    std::vector<std::int8_t> values_; // per literal code: 1 true, -1 false, 0 unassigned
    std::vector<var_data> vars_;      // per variable: level and reason
    buffer<lit> trail_;               // assigned literals in assignment order
    std::vector<int> trail_limits_;   // trail_ size when each decision level was opened
    std::size_t queue_head_ = 0;      // trail_[queue_head_..] still to propagate
    void assign(lit l, std::uint32_t reason);
    void new_decision_level();
    void backtrack(int level);
    bool propagate_units(); // BCP; false on conflict (conflict_ set)
    bool propagate();       // BCP + propagator until fixpoint; false on conflict or unsat

    // --- clause storage and watches (clause_arena.hpp, watch.hpp) ------------------------------
    clause_arena arena_;                        // clauses of size >= 3
    std::vector<std::vector<watcher>> watches_; // per literal: clauses watching it
    std::vector<clause_ref> learnts_;           // learnt arena clauses (for reduce)
    std::size_t irredundant_clauses_ = 0;       // irredundant clauses of size >= 2
    std::vector<lit> add_buffer_;               // add_clause: the normalised clause
    std::uint32_t attach(std::span<const lit> literals, bool learnt,
                         unsigned lbd);                       // returns the reason for literals[0]
    bool normalise_at_root(std::vector<lit>& literals) const; // sort, dedupe, drop level-0 false; false = satisfied

    // --- conflict analysis (analyze.hpp) -------------------------------------------------------
    std::uint32_t conflict_ = reason_none;   // reason encoding of the conflicting clause
    lit conflict_binary_[2];                 // its literals when it is binary
    std::vector<std::uint8_t> seen_;         // per variable: marked during analysis
    buffer<lit> learnt_clause_;              // analyze: the clause being learnt
    buffer<lit> analyze_stack_;              // lit_redundant: the DFS stack
    buffer<lit> analyze_toclear_;            // analyze: literals whose seen_ mark must be cleared
    std::vector<std::uint32_t> level_stamp_; // compute_lbd: per level, the stamp of the last visit
    std::uint32_t lbd_stamp_ = 0;            // compute_lbd: the current stamp
    int analyze(unsigned& lbd);              // first UIP; returns the backjump level
    bool lit_redundant(lit p, std::uint32_t abstract_levels);
    std::uint32_t abstract_level(var v) const { return 1u << (vars_[v].level & 31); }
    template <class Literals> unsigned compute_lbd(const Literals& literals, std::size_t n);
    void learn(unsigned lbd); // store learnt_clause_ and assert its first literal

    // --- decisions (decide.hpp) ----------------------------------------------------------------
    var_heap order_;                   // unassigned variables by activity
    std::vector<double> activity_;     // per variable: EVSIDS activity
    double var_increment_ = 1;         // added to a bumped variable's activity
    std::vector<std::uint8_t> phase_;  // per variable: 1 = negated (the saved or default phase)
    double clause_increment_ = 1;      // added to a bumped learnt clause's activity
    std::size_t fixed_at_cleanup_ = 0; // variables fixed at level 0 when order_ last dropped them
    decision_groups groups_;           // decided before order_ (add_decision_group)
    std::size_t groups_fixed_ = 0;     // variables fixed at level 0 when groups_ last dropped them
    void drop_fixed_from_order();      // at level 0
    void bump_var(var v);
    void bump_clause(clause_ref c);
    void decay_activities();
    lit pick_branch();

    // --- restarts (restart.hpp) ----------------------------------------------------------------
    struct moving_average { // exponential moving average with an exact start
        double value = 0, alpha = 1, target = 0;
        void update(double x) {
            value += alpha * (x - value);
            if (alpha > target) alpha = std::max(target, alpha / (1 + alpha));
        }
    };
    moving_average lbd_fast_, lbd_slow_, trail_average_;
    std::int64_t conflicts_since_restart_ = 0;
    std::int64_t luby_index_ = 0; // position in the Luby sequence
    std::int64_t luby_limit_ = 0; // conflicts allowed before the next luby restart
    void init_restarts();
    void on_conflict_for_restart(unsigned lbd);
    bool restart_due() const;
    void restart();

    // --- learnt-clause reduction (reduce.hpp) ---------------------------------------------------
    std::int64_t reduce_interval_ = 0; // conflicts between reductions
    std::int64_t next_reduce_ = 0;     // stats_.conflicts value of the next reduction
    std::vector<clause_ref> reduce_candidates_;
    bool locked(clause_ref c) const;
    void reduce();
    void collect_garbage();

    // --- assumptions (assumptions.hpp) ---------------------------------------------------------
    std::vector<lit> assumptions_; // of the current solve call
    std::vector<lit> failed_;      // failed_assumptions()
    void analyze_final(lit p);     // p is an assumption found false: fill failed_

    // --- the propagator: clauses added during search (integrate.hpp) ---------------------------
    [[no_unique_address]] propagator_pointer propagator_{};
    std::vector<std::uint8_t> observed_;                               // per variable: notify the propagator
    std::vector<lit> pending_literals_;                                // clauses added during search, back to back
    std::vector<std::pair<std::size_t, clause_kind>> pending_clauses_; // their ends and kinds
    std::size_t pending_next_ = 0;                                     // first clause not yet integrated
    std::vector<lit> integrate_buffer_;
    bool integrate_pending(); // false on conflict (conflict_ set) or unsat
    bool integrate(std::vector<lit>& literals, clause_kind kind);
    bool pending_has_falsified_clause() const;

    // --- search and limits (search.hpp) --------------------------------------------------------
    config config_;
    statistics stats_;
    bool okay_ = true; // false once the formula is unsat
    std::vector<lbool> model_;
    std::vector<lit> model_nogood_; // decision_nogood() of model_
    std::chrono::steady_clock::time_point deadline_;
    std::int64_t conflict_budget_end_ = -1;
    result search();
    bool out_of_budget() const;

    // --- invariants, for assert() in debug builds only (invariants.hpp) -------------------------
#ifndef NDEBUG
    bool trail_holds() const;       // levels, values and reasons along the trail: O(trail)
    bool watches_hold() const;      // every clause watched by its first two literals: O(watches + arena)
    bool conflict_is_false() const; // every literal of conflict_ is false: O(its size)
    bool learnt_clause_holds(int backjump, unsigned lbd) const; // what analyze ensures: O(trail)
#endif
};

} // namespace hybrid::sat

#include "propagate.hpp"
#include "integrate.hpp"
#include "analyze.hpp"
#include "decide.hpp"
#include "restart.hpp"
#include "reduce.hpp"
#include "assumptions.hpp"
#include "enumerate.hpp"
#include "search.hpp"
#include "invariants.hpp"
