#include "planners.hpp"

HYBRID_INSTANTIATE_PLANNERS(manipulation::domain);
