#pragma once
// What the benchmarks that run one setting off and on, side by side in one
// process, share: their arguments (SEEDS TIMEOUT FILE...) and the geometric
// means of off/on over the runs that both finished in over 0.1 s.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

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

} // namespace bench
