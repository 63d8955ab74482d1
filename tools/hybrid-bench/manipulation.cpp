// The manipulation configurations of the benchmark: the paper's four (one
// strategy on both checks), three beyond the paper, and PRE and INT with the
// state-space search (PRE/states, INT/states).
#include <boost/hana/tuple.hpp>
#include <boost/hana/type.hpp>

#include <hybrid/bench/configuration.hpp>
#include <hybrid/plan.hpp>

#include "hybrid-bench/sweep_request.hpp"
#include "manipulation/domain.hpp"
#include "manipulation/load.hpp"
#include "manipulation/planners.hpp"

namespace hybrid_bench {

namespace {

using namespace hybrid;
using manipulation::payload_check;
using manipulation::robots_check;
template <class... P> using manipulation_planner = planner<manipulation::domain, P...>;

const auto& configurations() {
    static const auto all = bench::configurations<manipulation::domain>(
        boost::hana::tuple_t<
            manipulation_planner<Filter<robots_check>, Filter<payload_check>>,
            manipulation_planner<Replan<robots_check>, Replan<payload_check>>,
            manipulation_planner<Pre<robots_check>, Pre<payload_check>>,
            manipulation_planner<Interleaved<robots_check>, Interleaved<payload_check>>,
            manipulation_planner<Replan<robots_check, replan_mode::incremental>,
                                 Replan<payload_check, replan_mode::incremental>>,
            manipulation_planner<Replan<robots_check, replan_mode::batch>, Replan<payload_check, replan_mode::batch>>,
            manipulation_planner<Interleaved<robots_check, lookahead::on>, Interleaved<payload_check, lookahead::on>>,
            manipulation_planner<search::state_space, Pre<robots_check>, Pre<payload_check>>,
            manipulation_planner<search::state_space, Interleaved<robots_check>, Interleaved<payload_check>>>);
    return all;
}

} // namespace

std::vector<std::string> manipulation_configs() { return labels(configurations()); }

std::vector<bench::run_record> sweep_manipulation(const sweep_request& request) {
    return sweep_domain("manipulation", configurations(), manipulation::load_instance, request);
}

} // namespace hybrid_bench
