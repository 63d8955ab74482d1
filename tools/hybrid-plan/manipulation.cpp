// hybrid-plan on manipulation instances: the L_rob and L_pay tables
// (--dump-check rob|pay), the renderer and the planners.
#include <iostream>

#include <hybrid_tools/cli/plan_run.hpp>

#include "manipulation/domain.hpp"
#include "manipulation/planners.hpp"
#include "manipulation/load.hpp"
#include "render/manipulation.hpp"
#include "render/write.hpp"

#include "cell_pair_table.hpp"
#include "request.hpp"

int hybrid_plan::run_manipulation(const nlohmann::json& file, const request& r) {
    using manipulation::cell;
    const manipulation::instance in = manipulation::parse_instance(file, r.instance_path);
    hybrid::cli::plan_hooks<manipulation::domain> hooks;
    hooks.render = [](const std::string& path, const manipulation::instance& i, const hybrid::model::ground_problem& g,
                      const hybrid::plan& p) {
        hybrid::render::write_scene(path, hybrid::render::manipulation_scene(i, g, p));
    };
    hooks.dump_check = [](const std::string& name, const manipulation::instance& i, std::ostream& out) {
        if (name == "rob")
            print_cell_pair_table<cell>(out, i.width, i.height,
                                        [&](cell ee0, cell ee1) { return manipulation::robots_clear(i, ee0, ee1); });
        else if (name == "pay")
            print_cell_pair_table<cell>(out, i.width, i.height,
                                        [&](cell a, cell b) { return manipulation::payload_clear(i, a, b); });
        else
            refuse_dump_check(name, hybrid::check_names<manipulation::domain>(), "rob, pay");
    };
    return hybrid::cli::run_plan<manipulation::domain>(in, r, hooks);
}
