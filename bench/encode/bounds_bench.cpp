// The reachability units (encode/reachability_units.hpp) on and off, side by
// side in one process: each instance file under each of its domain's
// configurations, ALL (cap 10 000), once per seed, the two settings one after
// the other. One line per instance, configuration and seed:
//   instance config seed plans off_s on_s off_conflicts on_conflicts
// and a last line per configuration with the geometric means of off_s/on_s and
// of the conflict ratio. Plans must agree (the units are implied clauses); a
// disagreement prints MISMATCH and makes the exit status 1.
//   bounds_bench SEEDS TIMEOUT FILE...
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
void compare(const typename P::instance_type& in, const std::string& name, const char* config, int seeds,
             double timeout) {
    for (int seed = 1; seed <= seeds; ++seed) {
        hybrid::solve_result r[2];
        for (int on = 0; on < 2; ++on) {
            hybrid::solve_options opt{.mode = hybrid::mode::all, .timeout = timeout, .keep_plans = false};
            opt.reachability_units = on == 1;
            opt.sat.seed = static_cast<std::uint64_t>(seed);
            r[on] = P(in).solve(opt);
        }
        const auto &off = r[0].stats, &on = r[1].stats;
        const bool done = !off.timed_out && !on.timed_out;
        if (done && off.plans != on.plans) {
            std::printf("MISMATCH %s %s seed %d: %llu plans without the units, %llu with\n", name.c_str(), config, seed,
                        static_cast<unsigned long long>(off.plans), static_cast<unsigned long long>(on.plans));
            status = 1;
        }
        std::printf("%-8s %-16s %4d %6llu %9.3f %9.3f %9llu %9llu%s\n", name.c_str(), config, seed,
                    static_cast<unsigned long long>(on.plans), off.time_all, on.time_all,
                    static_cast<unsigned long long>(off.conflicts), static_cast<unsigned long long>(on.conflicts),
                    done ? "" : " (timed out)");
        summary.add(config, off, on);
    }
}

} // namespace

int main(int argc, char** argv) {
    const auto args = bench::parse_off_on(argc, argv, "bounds_bench");
    const int seeds = args.seeds;
    const double timeout = args.timeout;
    using namespace hybrid;
    std::printf("instance config           seed  plans     off_s      on_s  off_confl  on_confl\n");
    for (const std::filesystem::path file : args.files) {
        const std::string name = file.stem().string();
        if (name.rfind("ll-", 0) == 0) {
            const auto in = legged::load_instance(file.string());
            compare<planner<legged::domain, Interleaved<legged::leg_reach>, Interleaved<legged::balance>>>(
                in, name, "all=int", seeds, timeout);
            compare<planner<legged::domain, Pre<legged::leg_reach>, Interleaved<legged::balance>>>(
                in, name, "leg=pre,bal=int", seeds, timeout);
        } else {
            const auto in = manipulation::load_instance(file.string());
            compare<planner<manipulation::domain, Interleaved<manipulation::robots_check>,
                            Interleaved<manipulation::payload_check>>>(in, name, "all=int", seeds, timeout);
            compare<planner<manipulation::domain, Pre<manipulation::robots_check>, Pre<manipulation::payload_check>>>(
                in, name, "all=pre", seeds, timeout);
        }
    }
    summary.print();
    return status;
}
