#pragma once
// Every planner of the warehouse domain and the engines they run, compiled once in
// planners.cpp: warehouse-plan and warehouse-bench include this header and link
// warehouse_planners instead of instantiating the engines in each of their units.
#include <hybrid/dispatch.hpp>
#include <hybrid/search/state_space.hpp>

#include "warehouse.hpp"

HYBRID_EXTERN_PLANNERS(warehouse::domain);
HYBRID_EXTERN_STATE_SPACE(warehouse::domain);
