// The action priority (solve_options::action_priority: the SAT search decides the
// action variables first, earlier steps first) off and on, side by side in one
// process: each instance file under its domain's SAT configurations, FIRST and ALL,
// once per seed, off first, then on. One line per instance, configuration, mode and
// seed:
//   instance config mode seed plans off_s on_s off_conflicts on_conflicts
// and a last line per configuration and mode with the geometric means of off_s/on_s
// and of the conflict ratio over the runs that both finished in over 0.1 s. Plans
// must agree (the priority changes the order of the search, not its clauses); a
// disagreement prints MISMATCH and makes the exit status 1.
//   priority_bench SEEDS TIMEOUT FILE...
// PRIORITY_BENCH_ONLY="all=repl first;all=int all" runs only those configurations and modes.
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

template <class P>
void compare(const typename P::instance_type& in, const std::string& name, const char* config,
             const bench::off_on_arguments& args) {
    const auto priority = [](hybrid::solve_options& opt, bool on) { opt.action_priority = on; };
    for (hybrid::mode mode : {hybrid::mode::first, hybrid::mode::all})
        if (!bench::compare_off_on<P>(in, name, config, mode, args, summary, "PRIORITY_BENCH_ONLY", priority))
            status = 1;
}

} // namespace

int main(int argc, char** argv) {
    const auto args = bench::parse_off_on(argc, argv, "priority_bench");
    using namespace hybrid;
    bench::print_off_on_header();
    for (const std::filesystem::path file : args.files) {
        const std::string name = file.stem().string();
        if (name.rfind("ll-", 0) == 0) {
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
