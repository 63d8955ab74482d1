#include "toy_planners.hpp"

HYBRID_INSTANTIATE_PLANNERS(toy::domain);
HYBRID_INSTANTIATE_STATE_SPACE(toy::domain);
