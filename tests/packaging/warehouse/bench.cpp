// warehouse-bench: hybrid-bench for the warehouse domain, on four configurations.
#include <boost/hana/tuple.hpp>
#include <boost/hana/type.hpp>

#include <hybrid_tools/cli/bench_main.hpp>

#include "load.hpp"
#include "planners.hpp"

int main(int argc, char** argv) {
    using namespace hybrid;
    using warehouse::clearance, warehouse::payload;
    return cli::bench_main<warehouse::domain>(
        argc, argv, "warehouse", warehouse::load_instance,
        boost::hana::tuple_t<planner<warehouse::domain, Filter<clearance>, Filter<payload>>,
                             planner<warehouse::domain, Replan<clearance>, Replan<payload>>,
                             planner<warehouse::domain, Interleaved<clearance>, Interleaved<payload>>,
                             planner<warehouse::domain, Pre<clearance>, Interleaved<payload>>>);
}
