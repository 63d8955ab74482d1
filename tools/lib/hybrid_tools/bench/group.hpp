#pragma once
// Records grouped as the tables and plots read them: per domain (in order of
// first appearance), per configuration (in sweep order), per instance.
#include <algorithm>
#include <string>
#include <vector>

#include "record.hpp"
#include <hybrid/detail/gcc_false_positives.hpp>

HYBRID_GCC_FALSE_POSITIVES_OFF
namespace hybrid::bench {

struct domain_runs {
    std::string domain;
    std::vector<std::string> configs, instances; ///< in sweep order
    std::vector<const run_record*> runs;
    /// The run of (instance, config, mode), or nullptr if it was not run.
    const run_record* find(const std::string& instance, const std::string& config, mode m) const {
        for (const auto* r : runs)
            if (r->instance == instance && r->config == config && r->mode == m) return r;
        return nullptr;
    }
};

inline std::vector<domain_runs> group_by_domain(const std::vector<run_record>& records) {
    std::vector<const run_record*> sorted;
    for (const auto& r : records) sorted.push_back(&r);
    std::stable_sort(sorted.begin(), sorted.end(), [](auto* a, auto* b) { return a->run < b->run; });
    std::vector<domain_runs> out;
    auto add_once = [](std::vector<std::string>& v, const std::string& s) {
        if (std::find(v.begin(), v.end(), s) == v.end()) v.push_back(s);
    };
    for (const auto& r : records) { // domains in the order the records came
        auto it = std::find_if(out.begin(), out.end(), [&](const auto& d) { return d.domain == r.domain; });
        if (it == out.end()) out.push_back({r.domain, {}, {}, {}});
    }
    for (auto* r : sorted) {
        auto& d = *std::find_if(out.begin(), out.end(), [&](const auto& g) { return g.domain == r->domain; });
        add_once(d.configs, r->config);
        add_once(d.instances, r->instance);
        d.runs.push_back(r);
    }
    return out;
}

} // namespace hybrid::bench
HYBRID_GCC_FALSE_POSITIVES_ON
