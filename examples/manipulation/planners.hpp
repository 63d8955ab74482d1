#pragma once
// Every planner of the manipulation domain (hybrid::make_planner's 8^k compositions),
// compiled once in planners.cpp: a program that includes this header links
// hybrid_manipulation_planners instead of instantiating them again.
#include <hybrid/dispatch.hpp>

#include "domain.hpp"

HYBRID_EXTERN_PLANNERS(manipulation::domain);
