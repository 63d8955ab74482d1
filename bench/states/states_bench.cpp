// The state-space search beside the SAT search, in one process and one run:
// for each instance file and strategy spec, both searches solve the same
// problem (FIRST or ALL, cap 10 000) and one line is printed per pair:
//   instance spec mode  sat_s states_s ratio  sat_plans states_plans  states largest edges
//   search_mb (the state tables and edges) peak_mb (the process so far: both searches)
// Plans are compared as canonical strings; a disagreement is printed as
// MISMATCH and makes the exit status 1. Built and run by run.sh.
// STATES_ONLY=1 skips the SAT search; NO_DOMAIN_BOUND=1 turns off the domain's
// goal bound (solve_options::domain_bound) in the state-space search.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include <sys/resource.h>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <hybrid/dispatch.hpp>
#include <hybrid/search/states/engine.hpp>

#include "legged/domain.hpp"
#include "legged/load.hpp"
#include "manipulation/domain.hpp"
#include "manipulation/load.hpp"

namespace {

hybrid::strategy::strategy_table table_of(const std::vector<hybrid::strategy_choice>& choices) {
    hybrid::strategy::strategy_table t;
    for (const auto& c : choices) {
        t.kinds.push_back(c.kind);
        t.lookahead.push_back(c.lookahead);
        if (c.kind == hybrid::strategy_kind::replan) t.mode = c.mode;
    }
    return t;
}

struct outcome {
    double seconds = 0;
    std::set<std::string> plans;
    hybrid::statistics stats;
};

template <class D>
bool compare(const std::string& name, const typename D::instance& in, const std::string& spec, hybrid::mode m,
             double timeout) {
    const auto choices = hybrid::parse_strategy_spec(spec, hybrid::check_names<D>());
    hybrid::solve_options opt{.mode = m, .max_plans = 10000, .timeout = timeout};
    opt.domain_bound = !std::getenv("NO_DOMAIN_BOUND");
    const auto g = hybrid::model::lower<D>(in);
    outcome sat, st;
    const bool states_only = std::getenv("STATES_ONLY") != nullptr; // no SAT run to compare with
    if (!states_only)
        hybrid::with_planner<D>(choices, [&]<class P>(P*) {
            P planner(in);
            auto r = planner.solve(opt);
            sat.stats = r.stats;
            for (const auto& p : r.plans) sat.plans.insert(hybrid::canonical(g, p));
        });
    {
        hybrid::search::states::state_engine<D> e(in, g, table_of(choices), opt);
        auto r = e.run(static_cast<int>(in.horizon));
        st.stats = r.stats;
        for (const auto& p : r.plans) st.plans.insert(hybrid::canonical(g, p));
    }
    sat.seconds = sat.stats.time_all;
    st.seconds = st.stats.time_all;
    const bool complete = !sat.stats.timed_out && !st.stats.timed_out && !st.stats.memory_out;
    // ALL below the cap: the same plans; at the cap, or FIRST: as many.
    const bool capped = sat.plans.size() >= opt.max_plans;
    const bool agree = states_only || (m == hybrid::mode::all && !capped ? sat.plans == st.plans
                                                                         : sat.plans.size() == st.plans.size());
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    std::printf(
        "%-8s %-18s %-5s %9.4f %9.4f %8.1f %6zu %6zu %9llu %8llu %10llu %8.1f %8.1f%s\n", name.c_str(), spec.c_str(),
        m == hybrid::mode::all ? "all" : "first", sat.seconds, st.seconds,
        st.seconds > 0 ? sat.seconds / st.seconds : 0.0, sat.plans.size(), st.plans.size(),
        static_cast<unsigned long long>(st.stats.states), static_cast<unsigned long long>(st.stats.largest_layer),
        static_cast<unsigned long long>(st.stats.edges), st.stats.search_mb, static_cast<double>(u.ru_maxrss) / 1024.0,
        !complete ? "  (stopped)"
        : agree   ? ""
                  : "  MISMATCH");
    std::fflush(stdout);
    return !complete || agree;
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 4) {
        std::fprintf(stderr, "usage: states_bench TIMEOUT first|all SPEC FILE...\n");
        return 1;
    }
    const double timeout = std::stod(argv[1]);
    const auto m = std::string(argv[2]) == "all" ? hybrid::mode::all : hybrid::mode::first;
    const std::string spec = argv[3];
    bool ok = true;
    for (int k = 4; k < argc; ++k) {
        const std::string file = argv[k];
        std::ifstream f(file);
        const auto domain = nlohmann::json::parse(f).value("domain", "");
        const std::string name = std::filesystem::path(file).stem().string();
        if (domain == "legged")
            ok = compare<legged::domain>(name, legged::load_instance(file), spec, m, timeout) && ok;
        else if (domain == "manipulation")
            ok = compare<manipulation::domain>(name, manipulation::load_instance(file), spec, m, timeout) && ok;
        else
            std::fprintf(stderr, "%s: unknown domain '%s'\n", file.c_str(), domain.c_str());
    }
    return ok ? 0 : 1;
}
