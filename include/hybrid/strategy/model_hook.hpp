#pragma once
// The SAT solver's one callback in a composition where no policy interleaves:
// asked about each total assignment, so that the engine post-checks and
// enumerates inside one search. It observes no variable and never propagates,
// so the solver compiles every other callback away (sat/propagator.hpp).
// Enumerating between solves instead (solve, block, solve again) measured 9.4×
// slower on rm-03 PRE ALL (10 000 plans), since each solve starts from level 0.
namespace hybrid::strategy {

struct model_hook {
    bool (*on_model)(void*) = nullptr; // true: accept the model; false: a clause was added, go on
    void* self = nullptr;
    template <class Solver> bool check_model(Solver&) { return on_model(self); }
};

} // namespace hybrid::strategy
