// hybrid-plan on manipulation instances: the L_rob and L_pay tables (--dump-check rob|pay)
// and the planners.
#include <iostream>

#include "manipulation/domain.hpp"
#include "manipulation/load.hpp"

#include "cell_pair_table.hpp"
#include "plan_instance.hpp"

int hybrid_plan::run_manipulation(const nlohmann::json& file, const request& r) {
    using manipulation::cell;
    const manipulation::instance in = manipulation::parse_instance(file, r.instance_path);
    if (!r.dump_check) return plan_instance<manipulation::domain>(in, r);

    if (*r.dump_check == "rob")
        print_cell_pair_table<cell>(std::cout, in.width, in.height,
                                    [&](cell ee0, cell ee1) { return manipulation::robots_clear(in, ee0, ee1); });
    else if (*r.dump_check == "pay")
        print_cell_pair_table<cell>(std::cout, in.width, in.height,
                                    [&](cell a, cell b) { return manipulation::payload_clear(in, a, b); });
    else
        refuse_dump_check(*r.dump_check, hybrid::check_names<manipulation::domain>(), "rob, pay");
    return exit_completed;
}
