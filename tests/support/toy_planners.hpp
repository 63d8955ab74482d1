#pragma once
// Every planner of the toy domain, compiled once (toy_planners.cpp, linked
// into every test), as the example domains' planners are.
#include <hybrid/dispatch.hpp>
#include <hybrid/search/state_space.hpp>

#include "toy_domain.hpp"

HYBRID_EXTERN_PLANNERS(toy::domain);
HYBRID_EXTERN_STATE_SPACE(toy::domain);
