#include "planners.hpp"

HYBRID_INSTANTIATE_PLANNERS(manipulation::domain);
HYBRID_INSTANTIATE_STATE_SPACE(manipulation::domain);
