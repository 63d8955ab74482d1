// The reachability units (encode/reachability_units.hpp) on and off, side by
// side in one process: each instance file under each of its domain's
// configurations, ALL (cap 10 000), once per seed, the two settings one after
// the other. One line per instance, configuration and seed:
//   instance config seed plans off_s on_s off_conflicts on_conflicts
// and a last line per configuration with the geometric means of off_s/on_s and
// of the conflict ratio. Plans must agree (the units are implied clauses); a
// disagreement prints MISMATCH and makes the exit status 1.
//   bounds_bench SEEDS TIMEOUT FILE...
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <hybrid/plan.hpp>

#include "legged/domain.hpp"
#include "legged/load.hpp"
#include "manipulation/domain.hpp"
#include "manipulation/load.hpp"

namespace {

struct means {
    double log_time = 0, log_conflicts = 0;
    int n = 0;
};

int status = 0;
std::map<std::string, means> summary;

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
        if (done && off.time_all > 0.1) {
            auto& m = summary[config];
            m.log_time += std::log(off.time_all / on.time_all);
            m.log_conflicts += std::log((off.conflicts + 1.0) / (on.conflicts + 1.0));
            ++m.n;
        }
    }
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 4) {
        std::fprintf(stderr, "usage: bounds_bench SEEDS TIMEOUT FILE...\n");
        return 2;
    }
    const int seeds = std::atoi(argv[1]);
    const double timeout = std::atof(argv[2]);
    using namespace hybrid;
    std::printf("instance config           seed  plans     off_s      on_s  off_confl  on_confl\n");
    for (int k = 3; k < argc; ++k) {
        const std::filesystem::path file = argv[k];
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
    for (const auto& [config, m] : summary)
        if (m.n)
            std::printf("geomean %s: time off/on %.2fx, conflicts off/on %.2fx over %d runs over 0.1 s\n",
                        config.c_str(), std::exp(m.log_time / m.n), std::exp(m.log_conflicts / m.n), m.n);
    return status;
}
