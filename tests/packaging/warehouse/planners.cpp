#include "planners.hpp"

HYBRID_INSTANTIATE_PLANNERS(warehouse::domain);
HYBRID_INSTANTIATE_STATE_SPACE(warehouse::domain);
