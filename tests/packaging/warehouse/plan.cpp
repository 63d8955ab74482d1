// warehouse-plan: hybrid-plan for the warehouse domain.
#include <hybrid_tools/cli/plan_main.hpp>

#include "load.hpp"
#include "planners.hpp"

int main(int argc, char** argv) {
    return hybrid::cli::plan_main<warehouse::domain>(argc, argv, warehouse::load_instance);
}
