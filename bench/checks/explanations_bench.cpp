// Explanations of check failures (the `explain` hook of model/check.hpp) off
// and on, side by side in one process: each legged instance file under INT,
// PRE+INT, INT-LA (ALL), REPL (FIRST and ALL), once per seed, the two settings one
// after the other (off first, then on). One line per instance, configuration and seed:
//   instance config mode seed plans off_s on_s off_conflicts on_conflicts
// and a last line per configuration and mode with the geometric means of
// off_s/on_s and of the conflict ratio over the runs that both finished in
// over 0.1 s. Plans must agree (an explanation only widens sound nogoods); a
// disagreement prints MISMATCH and makes the exit status 1.
//   explanations_bench SEEDS TIMEOUT FILE...
// EXPLANATIONS_BENCH_ONLY="all=repl first;all=int all" runs only those configurations and modes.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

#include <hybrid/plan.hpp>

#include "common/off_on.hpp"
#include "legged/domain.hpp"
#include "legged/load.hpp"

namespace {

int status = 0;
bench::off_on_summary summary;

template <class P>
void compare(const typename P::instance_type& in, const std::string& name, const char* config, hybrid::mode mode,
             int seeds, double timeout) {
    const char* mode_name = mode == hybrid::mode::first ? "first" : "all";
    const std::string key = std::string(config) + " " + mode_name;
    if (const char* only = std::getenv("EXPLANATIONS_BENCH_ONLY");
        only && std::string(only).find(key) == std::string::npos)
        return;
    for (int seed = 1; seed <= seeds; ++seed) {
        hybrid::solve_result r[2];
        std::set<std::string> plans[2];
        for (int on = 0; on < 2; ++on) {
            hybrid::solve_options opt{.mode = mode, .timeout = timeout};
            opt.check_explanations = on == 1;
            opt.sat.seed = static_cast<std::uint64_t>(seed);
            P p(in);
            r[on] = p.solve(opt);
            if (mode == hybrid::mode::all)
                for (const auto& x : r[on].plans) plans[on].insert(hybrid::canonical(p.problem(), x));
        }
        const auto &off = r[0].stats, &on = r[1].stats;
        const bool done = !off.timed_out && !on.timed_out;
        if (done && (off.plans != on.plans || plans[0] != plans[1])) {
            std::printf("MISMATCH %s %s %s seed %d: %llu plans without explanations, %llu with\n", name.c_str(), config,
                        mode_name, seed, static_cast<unsigned long long>(off.plans),
                        static_cast<unsigned long long>(on.plans));
            status = 1;
        }
        std::printf("%-6s %-16s %-5s %4d %6llu %8.3f%s %8.3f%s %9llu %9llu\n", name.c_str(), config, mode_name, seed,
                    static_cast<unsigned long long>(on.plans), off.time_all, off.timed_out ? "*" : " ", on.time_all,
                    on.timed_out ? "*" : " ", static_cast<unsigned long long>(off.conflicts),
                    static_cast<unsigned long long>(on.conflicts));
        std::fflush(stdout);
        summary.add(key, off, on);
    }
}

} // namespace

int main(int argc, char** argv) {
    const auto args = bench::parse_off_on(argc, argv, "explanations_bench");
    const int seeds = args.seeds;
    const double timeout = args.timeout;
    using namespace hybrid;
    using legged::balance;
    using legged::leg_reach;
    std::printf("instance config        mode  seed  plans    off_s     on_s  off_confl  on_confl   (*: timed out)\n");
    for (const std::filesystem::path file : args.files) {
        const std::string name = file.stem().string();
        const auto in = legged::load_instance(file.string());
        compare<planner<legged::domain, Interleaved<leg_reach>, Interleaved<balance>>>(in, name, "all=int", mode::all,
                                                                                       seeds, timeout);
        compare<planner<legged::domain, Pre<leg_reach>, Interleaved<balance>>>(in, name, "leg=pre,bal=int", mode::all,
                                                                               seeds, timeout);
        compare<planner<legged::domain, Interleaved<leg_reach, lookahead::on>, Interleaved<balance, lookahead::on>>>(
            in, name, "all=int-la", mode::all, seeds, timeout);
        compare<planner<legged::domain, Replan<leg_reach>, Replan<balance>>>(in, name, "all=repl", mode::first, seeds,
                                                                             timeout);
        compare<planner<legged::domain, Replan<leg_reach>, Replan<balance>>>(in, name, "all=repl", mode::all, seeds,
                                                                             timeout);
    }
    summary.print();
    return status;
}
