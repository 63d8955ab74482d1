#pragma once
// The SAT layer: hybrid::sat::solver<Propagator>, its configuration and statistics, the
// propagator contract, and DIMACS input and output.
#include "sat/types.hpp"
#include "sat/config.hpp"
#include "sat/statistics.hpp"
#include "sat/propagator.hpp"
#include "sat/solver.hpp"
#include "sat/dimacs.hpp"
