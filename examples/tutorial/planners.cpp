#include "planners.hpp"

HYBRID_INSTANTIATE_PLANNERS(fetch::domain);
HYBRID_INSTANTIATE_STATE_SPACE(fetch::domain);
