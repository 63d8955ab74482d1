#pragma once
// Every planner of the tutorial's fetch domain and the engines they run (SAT and
// state space), compiled once in planners.cpp for the tests and snippets that plan
// on it (hybrid_compiled_engines in examples/CMakeLists.txt).
#include <hybrid/dispatch.hpp>
#include <hybrid/search/state_space.hpp>

#include "fetch.hpp"

HYBRID_EXTERN_PLANNERS(fetch::domain);
HYBRID_EXTERN_STATE_SPACE(fetch::domain);
