#include "toy_planners.hpp"

HYBRID_INSTANTIATE_PLANNERS(toy::domain);
