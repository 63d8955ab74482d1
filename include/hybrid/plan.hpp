#pragma once
// The umbrella header: the domain language, the strategies and the planner.
// Geometry helpers and the benchmark facility are included separately.
#include "error.hpp"
#include "model/action.hpp"
#include "model/check.hpp"
#include "model/domain.hpp"
#include "model/fluent.hpp"
#include "model/list.hpp"
#include "model/objects.hpp"
#include "model/plan.hpp"
#include "planner.hpp"
#include "stats.hpp"
#include "strategy/policies.hpp"
