// hybrid-plan on legged instances: the L_leg table (--dump-check leg), the
// renderer and the planners.
#include <iostream>

#include <hybrid_tools/cli/plan_run.hpp>

#include "legged/domain.hpp"
#include "legged/planners.hpp"
#include "legged/load.hpp"
#include "render/legged.hpp"
#include "render/write.hpp"

#include "cell_pair_table.hpp"
#include "request.hpp"

int hybrid_plan::run_legged(const nlohmann::json& file, const request& r) {
    const legged::instance in = legged::parse_instance(file, r.instance_path);
    hybrid::cli::plan_hooks<legged::domain> hooks;
    hooks.render = [](const std::string& path, const legged::instance& i, const hybrid::model::ground_problem& g,
                      const hybrid::plan& p) {
        hybrid::render::write_scene(path, hybrid::render::legged_scene(i, g, p));
    };
    hooks.dump_check = [](const std::string& name, const legged::instance& i, std::ostream& out) {
        if (name != "leg") refuse_dump_check(name, hybrid::check_names<legged::domain>(), "leg");
        print_cell_pair_table<legged::cell>(out, i.width, i.height, [&](legged::cell leg, legged::cell cm) {
            return legged::leg_in_reach(i.geo, leg, cm);
        });
    };
    return hybrid::cli::run_plan<legged::domain>(in, r, hooks);
}
