// The legged configurations of the benchmark: the paper's six (PRE on the
// leg check, which has a small input space, and FILT, REPL or INT on
// balance; or one strategy on both), three beyond the paper, and INT and PRE+INT
// with the state-space search (INT/states, PRE+INT/states).
#include <boost/hana/tuple.hpp>
#include <boost/hana/type.hpp>

#include <hybrid/bench/configuration.hpp>
#include <hybrid/plan.hpp>

#include "hybrid-bench/sweep_request.hpp"
#include "legged/domain.hpp"
#include "legged/load.hpp"
#include "legged/planners.hpp"

namespace hybrid_bench {

namespace {

using namespace hybrid;
using legged::balance;
using legged::leg_reach;
template <class... P> using legged_planner = planner<legged::domain, P...>;

const auto& configurations() {
    static const auto all = bench::configurations<legged::domain>(
        boost::hana::tuple_t<
            legged_planner<Filter<leg_reach>, Filter<balance>>, legged_planner<Replan<leg_reach>, Replan<balance>>,
            legged_planner<Interleaved<leg_reach>, Interleaved<balance>>,
            legged_planner<Pre<leg_reach>, Filter<balance>>, legged_planner<Pre<leg_reach>, Replan<balance>>,
            legged_planner<Pre<leg_reach>, Interleaved<balance>>,
            legged_planner<Replan<leg_reach, replan_mode::incremental>, Replan<balance, replan_mode::incremental>>,
            legged_planner<Replan<leg_reach, replan_mode::batch>, Replan<balance, replan_mode::batch>>,
            legged_planner<Interleaved<leg_reach, lookahead::on>, Interleaved<balance, lookahead::on>>,
            legged_planner<search::state_space, Interleaved<leg_reach>, Interleaved<balance>>,
            legged_planner<search::state_space, Pre<leg_reach>, Interleaved<balance>>>);
    return all;
}

} // namespace

std::vector<std::string> legged_configs() { return labels(configurations()); }

std::vector<bench::run_record> sweep_legged(const sweep_request& request) {
    return sweep_domain("legged", configurations(), legged::load_instance, request);
}

} // namespace hybrid_bench
