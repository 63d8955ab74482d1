// Compile-time composition against run-time dispatch through a virtual
// interface: the same strategies, the same instance, side by side in one run.
// Prints one Markdown row per (instance, strategy): median wall time of each
// variant over R repetitions and their ratio.
#include <algorithm>
#include <chrono>
#include <iostream>
#include <string>
#include <vector>

#include <hybrid/dispatch.hpp>
#include <hybrid/runtime_planner.hpp>

#include "legged/domain.hpp"
#include "legged/load.hpp"
#include "manipulation/domain.hpp"
#include "manipulation/load.hpp"

namespace {

template <class F> double median_seconds(int reps, F&& f) {
    std::vector<double> t;
    for (int i = 0; i < reps; ++i) {
        auto t0 = std::chrono::steady_clock::now();
        f();
        t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

template <class D>
void compare(const typename D::instance& in, const std::string& name, const std::string& spec, int reps) {
    const auto choices = hybrid::parse_strategy_spec(spec, hybrid::check_names<D>());
    const hybrid::solve_options opt{.mode = hybrid::mode::all, .max_plans = 10000, .timeout = 120};
    std::uint64_t plans_static = 0, plans_dynamic = 0;
    double t_static = 0;
    hybrid::with_planner<D>(choices, [&]<class P>(P*) {
        P planner(in);
        t_static = median_seconds(reps, [&] { plans_static = planner.solve(opt).stats.plans; });
        return 0;
    });
    const auto dynamic = hybrid::make_runtime_planner<D>(in, choices);
    double t_dynamic = median_seconds(reps, [&] { plans_dynamic = dynamic->solve(opt).stats.plans; });
    std::cout << "| " << name << " | " << spec << " | " << plans_static << " | " << plans_dynamic << " | " << t_static
              << " | " << t_dynamic << " | " << t_static / t_dynamic << " |" << std::endl;
    if (plans_static != plans_dynamic) throw std::runtime_error("the two variants disagree on " + name);
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::cerr << "usage: dispatch_bench EXAMPLES_DIR [REPS]\n";
        return 1;
    }
    const std::string examples = argv[1];
    const int reps = argc > 2 ? std::stoi(argv[2]) : 5;
    std::cout << "| instance | strategy | plans (compile-time) | plans (virtual) | compile-time s | virtual s | ratio |\n"
              << "|---|---|---|---|---|---|---|\n";
    // Runs that finish ALL within seconds (FILT and REPL on the legged instances do not).
    for (std::string i : {"ll-01", "ll-02", "ll-04"}) {
        auto in = legged::load_instance(examples + "/legged/instances/" + i + ".json");
        for (std::string spec : {"all=int", "leg=pre,bal=int", "all=repl-inc"}) compare<legged::domain>(in, i, spec, reps);
    }
    {
        auto in = legged::load_instance(examples + "/legged/instances/ll-01.json");
        for (std::string spec : {"leg=pre,bal=filt", "leg=pre,bal=repl"}) compare<legged::domain>(in, "ll-01", spec, reps);
    }
    for (std::string i : {"rm-01", "rm-02"}) {
        auto in = manipulation::load_instance(examples + "/manipulation/instances/" + i + ".json");
        for (std::string spec : {"all=int", "all=pre", "all=repl"}) compare<manipulation::domain>(in, i, spec, reps);
        if (i == "rm-02") compare<manipulation::domain>(in, i, "all=filt", reps);  // rm-01: FILT finds no plan in minutes
    }
}
