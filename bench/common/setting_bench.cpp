// One search setting of solve_options off and on, side by side in one process: each
// instance file under its domain's SAT configurations, FIRST and ALL, once per seed,
// off first, then on. SETTING is
//   action_priority  the SAT search decides the action variables first, earlier steps first
//   lift_nogoods     Interleaved adds each check nogood in every state (only the
//                    configurations that interleave a check run: it changes no other)
//   implied_clauses  the domain's implied clauses in every state of the encoding
//                    (only the domains with an `implied` hook: manipulation)
//   warm_learnts     a Replan restart's fresh solver takes the old one's learnt
//                    clauses of low lbd (it changes only Replan: the others never restart)
//   chronological    solve_options::decisions: activity (off) against chronological (on),
//                    whatever the automatic choice would be
// One line per instance, configuration, mode and seed:
//   instance config mode seed plans off_s on_s off_conflicts on_conflicts
// and a last line per configuration and mode with the geometric means of off_s/on_s
// and of the conflict ratio over the runs that both finished in over 0.1 s. Plans
// must agree (both settings change the path of the search, not its models); a
// disagreement prints MISMATCH and makes the exit status 1.
//   setting_bench SETTING SEEDS TIMEOUT FILE...
// SETTING_BENCH_ONLY="all=repl first;all=int all" runs only those configurations and modes.
#include <cstdio>
#include <filesystem>
#include <string>

#include <hybrid/plan.hpp>

#include "common/off_on.hpp"
#include "legged/domain.hpp"
#include "legged/load.hpp"
#include "manipulation/domain.hpp"
#include "manipulation/load.hpp"

namespace {

int status = 0;
bench::off_on_summary summary;
std::string setting;

void set(hybrid::solve_options& opt, bool on) {
    if (setting == "lift_nogoods")
        opt.lift_nogoods = on;
    else if (setting == "implied_clauses")
        opt.implied_clauses = on;
    else if (setting == "warm_learnts")
        opt.warm_learnts = on;
    else if (setting == "chronological")
        opt.decisions = on ? hybrid::decision_order::chronological : hybrid::decision_order::activity;
    else
        opt.action_priority = on;
}

template <class P>
void compare(const typename P::instance_type& in, const std::string& name, const char* config,
             const bench::off_on_arguments& args) {
    if (setting == "lift_nogoods" && !P::engine_type::interleaves) return; // it changes no other
    for (hybrid::mode mode : {hybrid::mode::first, hybrid::mode::all})
        if (!bench::compare_off_on<P>(in, name, config, mode, args, summary, "SETTING_BENCH_ONLY", set)) status = 1;
}

} // namespace

int main(int argc, char** argv) {
    setting = argc > 1 ? argv[1] : "";
    if (setting != "action_priority" && setting != "lift_nogoods" && setting != "implied_clauses" &&
        setting != "warm_learnts" && setting != "chronological") {
        std::fprintf(stderr, "usage: setting_bench action_priority|lift_nogoods|implied_clauses|warm_learnts|"
                             "chronological SEEDS TIMEOUT FILE...\n");
        return 2;
    }
    const auto args = bench::parse_off_on(argc - 1, argv + 1, "setting_bench SETTING");
    using namespace hybrid;
    bench::print_off_on_header();
    for (const std::filesystem::path file : args.files) {
        const std::string name = file.stem().string();
        if (name.rfind("ll-", 0) == 0 || name.rfind("gl-", 0) == 0) { // public or generated legged
            if (setting == "implied_clauses") continue;               // legged states none
            using legged::balance, legged::leg_reach;
            const auto in = legged::load_instance(file.string());
            compare<planner<legged::domain, Interleaved<leg_reach>, Interleaved<balance>>>(in, name, "all=int", args);
            compare<planner<legged::domain, Pre<leg_reach>, Interleaved<balance>>>(in, name, "leg=pre,bal=int", args);
            compare<planner<legged::domain, Replan<leg_reach>, Replan<balance>>>(in, name, "all=repl", args);
        } else {
            using manipulation::payload_check, manipulation::robots_check;
            const auto in = manipulation::load_instance(file.string());
            compare<planner<manipulation::domain, Interleaved<robots_check>, Interleaved<payload_check>>>(
                in, name, "all=int", args);
            compare<planner<manipulation::domain, Pre<robots_check>, Pre<payload_check>>>(in, name, "all=pre", args);
        }
    }
    summary.print();
    return status;
}
