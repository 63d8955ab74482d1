#include "planners.hpp"

HYBRID_INSTANTIATE_PLANNERS(legged::domain);
