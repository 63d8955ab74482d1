// Plans an instance file (FIRST, every check interleaved) and renders the plan
// found to an .html page or .svg frames; prints the plan's number of steps.
// The browser test (browser.sh) drives it.
#include <fstream>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "legged/load.hpp"
#include "legged/planners.hpp"
#include "manipulation/load.hpp"
#include "manipulation/planners.hpp"
#include "render/render.hpp"

namespace {
template <class D, class... Policies, class Instance> int plan_and_render(const Instance& in, const std::string& out) {
    hybrid::planner<D, Policies...> planner(in);
    auto result = planner.solve({.mode = hybrid::mode::first});
    if (result.plans.empty()) throw hybrid::input_error("no feasible plan at the instance's horizon");
    hybrid::render::write_rendering(out, in, planner.problem(), result.plans.front());
    std::cout << result.plans.front().steps.size() << '\n';
    return 0;
}
} // namespace

int main(int argc, char** argv) try {
    if (argc != 3) throw hybrid::usage_error("usage: render_make_page INSTANCE.json OUT.html|OUT.svg");
    const std::string path = argv[1];
    std::ifstream file(path);
    if (!file) throw hybrid::input_error(path + ": cannot open");
    const auto domain = nlohmann::json::parse(file, nullptr, false).value("domain", "");
    if (domain == "manipulation")
        return plan_and_render<manipulation::domain, hybrid::Interleaved<manipulation::robots_check>,
                               hybrid::Interleaved<manipulation::payload_check>>(manipulation::load_instance(path),
                                                                                 argv[2]);
    return plan_and_render<legged::domain, hybrid::Interleaved<legged::leg_reach>,
                           hybrid::Interleaved<legged::balance>>(legged::load_instance(path), argv[2]);
} catch (const std::exception& e) {
    std::cerr << "render_make_page: " << e.what() << '\n';
    return 1;
}
