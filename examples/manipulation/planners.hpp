#pragma once
// Every planner of the manipulation domain (hybrid::make_planner's 8^k compositions)
// and the engines they run (SAT and state space),
// compiled once in planners.cpp: a program that includes this header links
// hybrid_manipulation_planners instead of instantiating them again.
#include <hybrid/dispatch.hpp>
#include <hybrid/search/state_space.hpp>

#include "domain.hpp"

HYBRID_EXTERN_PLANNERS(manipulation::domain);
HYBRID_EXTERN_STATE_SPACE(manipulation::domain);
