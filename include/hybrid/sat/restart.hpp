#pragma once
// Restarts. Luby: restart after luby(i)·unit conflicts (Luby, Sinclair & Zuckerman 1993;
// MiniSat). Glucose: restart when the recent learnt clauses are worse than the long-run
// average, fast·K > slow (Audemard & Simon, CP 2012), with moving averages instead of
// Glucose's bounded queue (Biere & Fröhlich, "Evaluating CDCL restart schemes", PoS 2015),
// and blocking: no restart while the trail is much longer than usual, since the solver
// may be close to a model.
#include <cmath>

#include "solver.hpp"

namespace hybrid::sat {

/// The Luby sequence 1 1 2 1 1 2 4 1 1 2 1 1 2 4 8 …, element i (from 0); MiniSat's formulation.
inline double luby(double y, std::int64_t i) {
    std::int64_t size = 1, seq = 0;
    while (size < i + 1) {
        ++seq;
        size = 2 * size + 1;
    }
    while (size - 1 != i) {
        size = (size - 1) >> 1;
        --seq;
        i = i % size;
    }
    return std::pow(y, static_cast<double>(seq));
}

template <class P> void solver<P>::init_restarts() {
    if (lbd_fast_.target == 0) {
        lbd_fast_.target = 1 / config_.restart_fast_window;
        lbd_slow_.target = 1 / config_.restart_slow_window;
        trail_average_.target = 1 / config_.blocking_window;
    }
    conflicts_since_restart_ = 0;
    luby_index_ = 0;
    luby_limit_ = static_cast<std::int64_t>(luby(2, 0) * config_.luby_unit);
}

template <class P> inline void solver<P>::on_conflict_for_restart(unsigned lbd) {
    ++conflicts_since_restart_;
    if (config_.restarts != restart_policy::glucose) return;
    lbd_fast_.update(lbd);
    lbd_slow_.update(lbd);
    const double trail = static_cast<double>(trail_.size());
    if (config_.restart_blocking && static_cast<std::int64_t>(stats_.conflicts) > config_.blocking_min_conflicts &&
        conflicts_since_restart_ >= static_cast<std::int64_t>(config_.restart_fast_window) &&
        trail > config_.blocking_margin * trail_average_.value)
        conflicts_since_restart_ = 0; // postpone: the fast average must refill first
    trail_average_.update(trail);
}

template <class P> inline bool solver<P>::restart_due() const {
    if (config_.restarts == restart_policy::luby) return conflicts_since_restart_ >= luby_limit_;
    return conflicts_since_restart_ >= static_cast<std::int64_t>(config_.restart_fast_window) &&
           lbd_fast_.value * config_.restart_margin > lbd_slow_.value;
}

template <class P> void solver<P>::restart() {
    backtrack(0);
    drop_fixed_from_order();
    ++stats_.restarts;
    conflicts_since_restart_ = 0;
    if (config_.restarts == restart_policy::luby)
        luby_limit_ = static_cast<std::int64_t>(luby(2, ++luby_index_) * config_.luby_unit);
}

} // namespace hybrid::sat
