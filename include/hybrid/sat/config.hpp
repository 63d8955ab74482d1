#pragma once
// Runtime knobs of the CDCL search, all in one table (CaDiCaL's options.hpp habit):
// nothing here changes the code that is compiled, only the numbers it runs with.
#include <atomic>
#include <cstdint>

namespace hybrid::sat {

enum class restart_policy {
    luby,    ///< MiniSat: restart after luby(i)·luby_unit conflicts (Luby, Sinclair & Zuckerman 1993)
    glucose, ///< Glucose: restart when recent learnt clauses are worse than usual (Audemard & Simon 2012)
};

struct config {
    // --- decisions (decide.hpp) -------------------------------------------------------------
    restart_policy restarts = restart_policy::glucose; // which restart schedule search.hpp follows
    double var_decay = 0.95;                           // EVSIDS: activity increment grows by 1/var_decay per conflict
    double clause_decay = 0.999;                       // learnt-clause activity decay, same scheme
    bool phase_saving = true;   // re-decide a variable with its last value (Pipatsrisawat & Darwiche 2007)
    bool default_phase = false; // value of a variable's first decision (MiniSat: false)
    std::uint64_t seed = 0;     // 0: deterministic; otherwise initial activities are jittered by this seed

    // --- restarts (restart.hpp) -------------------------------------------------------------
    int luby_unit = 100;                         // luby: conflicts per unit of the Luby sequence
    double restart_fast_window = 50;             // glucose: window of the fast LBD moving average
    double restart_slow_window = 10000;          // glucose: window of the slow LBD moving average
    double restart_margin = 0.8;                 // glucose K: restart when fast·K > slow
    bool restart_blocking = true;                // glucose: postpone a restart when the trail is unusually long
    double blocking_margin = 1.4;                // glucose R: block when trail > R · average trail
    double blocking_window = 5000;               // window of the trail-length moving average
    std::int64_t blocking_min_conflicts = 10000; // no blocking before this many conflicts

    // --- learnt-clause reduction (reduce.hpp) ------------------------------------------------
    unsigned core_lbd = 2;               // learnt clauses with lbd <= core_lbd are kept forever
    unsigned tier2_lbd = 6;              // lbd <= tier2_lbd: kept while used between two reductions
    std::int64_t reduce_first = 2000;    // conflicts before the first reduction
    std::int64_t reduce_increment = 300; // the interval between reductions grows by this much

    // --- resource limits (search.hpp) --------------------------------------------------------
    std::int64_t conflict_limit = -1;             // per solve call, -1 = none
    double time_limit = 0;                        // seconds per solve call, 0 = none (steady_clock)
    const std::atomic<bool>* interrupt = nullptr; // polled in the search loop; true stops with result::unknown
};

} // namespace hybrid::sat
