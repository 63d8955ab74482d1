#pragma once
// The SAT search template, the planner's default: the CDCL search of sat/
// over the encoding of encode/, with the policies' hooks (strategy/engine.hpp).
#include "../strategy/engine.hpp"
#include "kind.hpp"

namespace hybrid::search {

struct sat {
    static constexpr bool is_search_template = true;
    static constexpr const char* name = "sat"; ///< as hybrid-plan --search names it
    template <class D, class... Policies> using engine = strategy::engine<D, Policies...>;
};

} // namespace hybrid::search
