#pragma once
// The state-space search template (search/states/): a planner over packed
// states under the same policies and plan semantics as the SAT search,
//     hybrid::planner<legged::domain, hybrid::search::state_space,
//                     hybrid::Pre<legged::leg_reach>, hybrid::Interleaved<legged::balance>>
// It runs the built-in strategies (strategy/catalogue.hpp), read from the
// composition as a table.
#include "../strategy/composition.hpp"
#include "kind.hpp"
#include "states/engine.hpp"

namespace hybrid::search {

struct state_space {
    static constexpr bool is_search_template = true;
    static constexpr const char* name = "states"; ///< as hybrid-plan --search names it

    template <class D, class... P> class engine : public states::state_engine<D> {
        using comp = strategy::composition<D, P...>;
        static_assert((requires { P::choice; } && ...),
                      "hybrid::search::state_space runs the built-in policies only (Pre, Interleaved, Filter, Replan)");

    public:
        engine(const typename D::instance& in, const model::ground_problem& g, const solve_options& opt)
            : states::state_engine<D>(in, g, comp::table(), opt) {}
    };
};

} // namespace hybrid::search

/// Declares that the state-space engine of D is instantiated in another translation
/// unit, by HYBRID_INSTANTIATE_STATE_SPACE(D): as HYBRID_EXTERN_PLANNERS does for the
/// SAT engines (dispatch.hpp).
#define HYBRID_EXTERN_STATE_SPACE(D) extern template class hybrid::search::states::state_engine<D>
/// Instantiates the state-space engine of D in this translation unit.
#define HYBRID_INSTANTIATE_STATE_SPACE(D) template class hybrid::search::states::state_engine<D>
