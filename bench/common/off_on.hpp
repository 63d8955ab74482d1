#pragma once
// What the benchmarks that run one setting off and on, side by side in one
// process, share: their arguments (SEEDS TIMEOUT FILE...) and the geometric
// means of off/on over the runs that both finished in over 0.1 s.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <hybrid/plan.hpp>
#include <hybrid/stats.hpp>

namespace bench {

struct off_on_arguments {
    int seeds = 0;
    double timeout = 0;
    std::vector<std::string> files;
};

/// argv: SEEDS TIMEOUT FILE...; prints the usage and exits with status 2 otherwise.
inline off_on_arguments parse_off_on(int argc, char** argv, const char* program) {
    char* end = nullptr;
    off_on_arguments a;
    if (argc >= 4) {
        a.seeds = static_cast<int>(std::strtol(argv[1], &end, 10));
        if (*end == '\0') a.timeout = std::strtod(argv[2], &end);
    }
    if (argc < 4 || *end != '\0' || a.seeds < 1 || a.timeout <= 0) {
        std::fprintf(stderr, "usage: %s SEEDS TIMEOUT FILE...   (SEEDS >= 1, TIMEOUT > 0 seconds)\n", program);
        std::exit(2);
    }
    a.files.assign(argv + 3, argv + argc);
    return a;
}

/// Geometric means of off/on (time, conflicts) per configuration, and timeouts.
class off_on_summary {
public:
    void add(const std::string& key, const hybrid::statistics& off, const hybrid::statistics& on) {
        auto& m = means_[key];
        m.off_timeouts += off.timed_out;
        m.on_timeouts += on.timed_out;
        if (off.timed_out || on.timed_out || off.time_all <= 0.1) return;
        m.log_time += std::log(off.time_all / on.time_all);
        m.log_conflicts += std::log((off.conflicts + 1.0) / (on.conflicts + 1.0));
        ++m.n;
    }
    /// One line per configuration: "geomean KEY: time off/on ..., conflicts off/on ...".
    void print() const {
        for (const auto& [key, m] : means_)
            std::printf("geomean %s: time off/on %.2fx, conflicts off/on %.2fx over %d runs over 0.1 s; timed out "
                        "%d off, %d on\n",
                        key.c_str(), m.n ? std::exp(m.log_time / m.n) : 1.0,
                        m.n ? std::exp(m.log_conflicts / m.n) : 1.0, m.n, m.off_timeouts, m.on_timeouts);
    }

private:
    struct means {
        double log_time = 0, log_conflicts = 0;
        int n = 0, off_timeouts = 0, on_timeouts = 0;
    };
    std::map<std::string, means> means_;
};

/// The column heads of compare_off_on's lines.
inline void print_off_on_header() {
    std::printf("instance config        mode  seed  plans    off_s     on_s  off_confl  on_confl   (*: timed out)\n");
}

/// Runs planner P on `in` once per seed with a setting off, then on (set(options, on)),
/// and prints one line per seed:
///   instance config mode seed plans off_s on_s off_conflicts on_conflicts
/// (a * after a time: timed out). The setting must not change the plans: on ALL the
/// plan sets are compared (the counts alone at the cap), and a disagreement prints
/// MISMATCH and returns false. The environment variable `only`, when set, names the
/// "config mode" keys to run.
template <class P, class Set>
bool compare_off_on(const typename P::instance_type& in, const std::string& name, const std::string& config,
                    hybrid::mode mode, const off_on_arguments& args, off_on_summary& summary, const char* only,
                    Set&& set) {
    const char* mode_name = mode == hybrid::mode::first ? "first" : "all";
    const std::string key = config + " " + mode_name;
    if (const char* keys = std::getenv(only); keys && std::string(keys).find(key) == std::string::npos) return true;
    bool agree = true;
    for (int seed = 1; seed <= args.seeds; ++seed) {
        hybrid::solve_result r[2];
        std::set<std::string> plans[2];
        for (int on = 0; on < 2; ++on) {
            hybrid::solve_options opt{.mode = mode, .timeout = args.timeout};
            set(opt, on == 1);
            opt.sat.seed = static_cast<std::uint64_t>(seed);
            P p(in);
            r[on] = p.solve(opt);
            if (mode == hybrid::mode::all)
                for (const auto& x : r[on].plans) plans[on].insert(hybrid::canonical(p.problem(), x));
        }
        const auto &off = r[0].stats, &on = r[1].stats;
        // At the cap of ALL each run keeps the first plans it finds: only the counts compare.
        const bool capped = off.plans >= hybrid::solve_options{}.max_plans;
        if (!off.timed_out && !on.timed_out && (off.plans != on.plans || (!capped && plans[0] != plans[1]))) {
            std::printf("MISMATCH %s %s %s seed %d: %llu plans off, %llu on\n", name.c_str(), config.c_str(), mode_name,
                        seed, static_cast<unsigned long long>(off.plans), static_cast<unsigned long long>(on.plans));
            agree = false;
        }
        std::printf("%-6s %-16s %-5s %4d %6llu %8.3f%s %8.3f%s %9llu %9llu\n", name.c_str(), config.c_str(), mode_name,
                    seed, static_cast<unsigned long long>(on.plans), off.time_all, off.timed_out ? "*" : " ",
                    on.time_all, on.timed_out ? "*" : " ", static_cast<unsigned long long>(off.conflicts),
                    static_cast<unsigned long long>(on.conflicts));
        std::fflush(stdout);
        summary.add(key, off, on);
    }
    return agree;
}

} // namespace bench
