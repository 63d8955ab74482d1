#pragma once
// The state-space search's own limits, and the ways a search stops early.
#include <cstddef>
#include <stdexcept>
#include <string>

namespace hybrid::search::states {

struct search_limits {
    std::size_t max_layer_states = 0; ///< most states in one layer (or one depth of the DFS memo), 0 = none
    std::size_t memory_mb = 0;        ///< most MiB the search's tables may take, 0 = none
};

/// Thrown inside the search when a limit of search_limits is reached.
struct search_stopped {
    std::string reason;
};

} // namespace hybrid::search::states
