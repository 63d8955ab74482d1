// hybrid-plan on legged instances: the L_leg table (--dump-check leg) and the planners.
#include <iostream>

#include "legged/domain.hpp"
#include "legged/load.hpp"

#include "cell_pair_table.hpp"
#include "plan_instance.hpp"

int hybrid_plan::run_legged(const nlohmann::json& file, const request& r) {
    const legged::instance in = legged::parse_instance(file, r.instance_path);
    if (!r.dump_check) return plan_instance<legged::domain>(in, r);

    if (*r.dump_check != "leg") refuse_dump_check(*r.dump_check, hybrid::check_names<legged::domain>(), "leg");
    print_cell_pair_table<legged::cell>(std::cout, in.width, in.height, [&](legged::cell leg, legged::cell cm) {
        return legged::leg_in_reach(in.geo, leg, cm);
    });
    return exit_completed;
}
