#include "planners.hpp"

HYBRID_INSTANTIATE_PLANNERS(legged::domain);
HYBRID_INSTANTIATE_STATE_SPACE(legged::domain);
