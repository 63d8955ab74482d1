#pragma once
// The benchmark facility (hybrid::bench): planner configurations as a
// Boost.Hana tuple of types, each run in a child process of its own, the
// paper's Tables I and II and plots. The tool side of the
// library (hybrid::tools): POSIX processes, nlohmann/json, gnuplot.
#include <hybrid/bench/configuration.hpp>

#include "bench/output.hpp"
#include "bench/sweep.hpp"
