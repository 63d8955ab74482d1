#pragma once
// Counters of the CDCL search, accumulated over all solve calls of one solver.
#include <cstdint>

namespace hybrid::sat {

struct statistics {
    std::uint64_t solves = 0;             // solve calls
    std::uint64_t decisions = 0;          // decisions, assumptions included
    std::uint64_t propagations = 0;       // literals whose watch lists were visited
    std::uint64_t conflicts = 0;          // conflicts analysed
    std::uint64_t restarts = 0;           // restarts performed
    std::uint64_t learnt_clauses = 0;     // clauses learnt by conflict analysis
    std::uint64_t learnt_literals = 0;    // their literals, after minimisation
    std::uint64_t minimised_literals = 0; // literals removed by minimisation
    std::uint64_t reductions = 0;         // learnt-clause reductions
    std::uint64_t removed_clauses = 0;    // learnt clauses deleted by them
    double seconds = 0;                   // wall time spent in solve calls
};

} // namespace hybrid::sat
