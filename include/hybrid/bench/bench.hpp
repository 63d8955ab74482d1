#pragma once
// The benchmark facility (hybrid::bench): planner configurations as a
// Boost.Hana tuple of types, each run in a child process of its own, the
// paper's Tables I and II and plots. Not part of hybrid/plan.hpp.
#include "configuration.hpp"
#include "output.hpp"
#include "sweep.hpp"
