// One composition of the paper's tables on one instance, over several seeds of the SAT
// search: seeds.sh builds this file against two trees (a baseline commit and this one),
// so it uses only what both have: planner<D, Policies...>, solve_options and its `sat`
// settings, the domains' loaders.
//   seeds legged|manipulation INSTANCE CONFIG first|all SEEDS TIMEOUT
// CONFIG: none, int, pre, pre+int (legged), filt, repl; legged's pre precomputes L_leg
// and leaves balance unchecked (its input space is too large). Prints one line
// per seed: "SEED CPU_SECONDS PLANS CONFLICTS TIMED_OUT PROPAGATIONS".
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include <hybrid/plan.hpp>

#include "legged/domain.hpp"
#include "legged/load.hpp"
#include "manipulation/domain.hpp"
#include "manipulation/load.hpp"

namespace {
// With SAME_SEARCH, the features that change the search path (they came after the
// table-driven engine) are turned off where this tree has them, so that both trees search
// the same way and the ratio measures the planner alone.
template <class Options> void same_search([[maybe_unused]] Options& opt) {
#ifdef SAME_SEARCH
    if constexpr (requires { opt.reachability_units; }) opt.reachability_units = false;
    if constexpr (requires { opt.check_explanations; }) opt.check_explanations = false;
#endif
}

template <class Planner, class Instance> int run(const Instance& in, bool all, int seeds, double timeout) {
    const Planner planner(in);
    for (int seed = 1; seed <= seeds; ++seed) {
        hybrid::solve_options opt;
        opt.mode = all ? hybrid::mode::all : hybrid::mode::first;
        opt.timeout = timeout;
        opt.sat.seed = static_cast<std::uint64_t>(seed);
        same_search(opt);
        const std::clock_t t0 = std::clock();
        const hybrid::solve_result r = planner.solve(opt);
        const double cpu = double(std::clock() - t0) / CLOCKS_PER_SEC;
        std::printf("%d %.4f %llu %llu %d %llu\n", seed, cpu, static_cast<unsigned long long>(r.stats.plans),
                    static_cast<unsigned long long>(r.stats.conflicts), r.stats.timed_out ? 1 : 0,
                    static_cast<unsigned long long>(r.stats.propagations));
    }
    return 0;
}

int usage() {
    std::fprintf(stderr,
                 "usage: seeds legged|manipulation INSTANCE none|int|pre|pre+int|filt|repl first|all SEEDS TIMEOUT\n");
    return 1;
}
} // namespace

int main(int argc, char** argv) {
    using namespace hybrid;
    if (argc != 7) return usage();
    const std::string domain = argv[1], path = argv[2], config = argv[3], mode = argv[4];
    const int seeds = std::atoi(argv[5]);
    const double timeout = std::atof(argv[6]);
    if ((mode != "first" && mode != "all") || seeds < 1 || !(timeout > 0)) return usage();
    const bool all = mode == "all";
    if (domain == "legged") {
        using legged::balance, legged::leg_reach;
        const legged::instance in = legged::load_instance(path);
        using D = legged::domain;
        if (config == "none") return run<planner<D>>(in, all, seeds, timeout);
        if (config == "int")
            return run<planner<D, Interleaved<leg_reach>, Interleaved<balance>>>(in, all, seeds, timeout);
        if (config == "pre") return run<planner<D, Pre<leg_reach>>>(in, all, seeds, timeout);
        if (config == "pre+int") return run<planner<D, Pre<leg_reach>, Interleaved<balance>>>(in, all, seeds, timeout);
        if (config == "filt") return run<planner<D, Filter<leg_reach>, Filter<balance>>>(in, all, seeds, timeout);
        if (config == "repl") return run<planner<D, Replan<leg_reach>, Replan<balance>>>(in, all, seeds, timeout);
    } else if (domain == "manipulation") {
        using manipulation::payload_check, manipulation::robots_check;
        const manipulation::instance in = manipulation::load_instance(path);
        using D = manipulation::domain;
        if (config == "none") return run<planner<D>>(in, all, seeds, timeout);
        if (config == "int")
            return run<planner<D, Interleaved<robots_check>, Interleaved<payload_check>>>(in, all, seeds, timeout);
        if (config == "pre") return run<planner<D, Pre<robots_check>, Pre<payload_check>>>(in, all, seeds, timeout);
        if (config == "filt")
            return run<planner<D, Filter<robots_check>, Filter<payload_check>>>(in, all, seeds, timeout);
        if (config == "repl")
            return run<planner<D, Replan<robots_check>, Replan<payload_check>>>(in, all, seeds, timeout);
    }
    return usage();
}
