#pragma once
// What main.cpp asks of a domain's translation unit: run these configurations
// on these instance files. Each domain's planners are instantiated in its own
// unit (legged.cpp, manipulation.cpp), so the two compile in parallel.
#include <string>
#include <vector>

#include <hybrid_tools/bench/record.hpp>
#include <hybrid_tools/bench/sweep.hpp>

namespace hybrid_bench {

struct sweep_request {
    std::vector<std::string> instance_paths;
    std::vector<std::string> configs; ///< labels; empty: the domain's defaults
    hybrid::bench::sweep_options options;
};

/// The labels of the domain's configurations, in order.
std::vector<std::string> legged_configs();
std::vector<std::string> manipulation_configs();

std::vector<hybrid::bench::run_record> sweep_legged(const sweep_request&);
std::vector<hybrid::bench::run_record> sweep_manipulation(const sweep_request&);

/// The part both domain units share: select, load, sweep.
template <class Instance, class Loader>
std::vector<hybrid::bench::run_record> sweep_domain(const std::string& domain,
                                                    const std::vector<hybrid::bench::configuration<Instance>>& all,
                                                    Loader loader, const sweep_request& request) {
    const auto configs = hybrid::bench::select(all, request.configs);
    const auto instances = hybrid::bench::load_instances(request.instance_paths, loader);
    return hybrid::bench::sweep(domain, configs, instances, request.options);
}

template <class Instance>
std::vector<std::string> labels(const std::vector<hybrid::bench::configuration<Instance>>& all) {
    std::vector<std::string> out;
    for (const auto& c : all) out.push_back(c.label);
    return out;
}

} // namespace hybrid_bench
