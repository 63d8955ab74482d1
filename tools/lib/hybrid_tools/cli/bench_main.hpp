#pragma once
// hybrid-bench for a domain of your own, in a few lines:
//
//     #include <hybrid_tools/cli/bench_main.hpp>
//     int main(int argc, char** argv) {
//         using namespace hybrid;
//         return cli::bench_main<my::domain>(argc, argv, "my-domain", my::load_instance, boost::hana::tuple_t<
//             planner<my::domain, Filter<my::reach>, Filter<my::load>>,
//             planner<my::domain, Interleaved<my::reach>, Pre<my::load>>>);
//     }
//
// gives the options of hybrid-bench (--instances, --configs by label, --timeout,
// --max-plans, --memory-limit, --jobs, --shard, --out, merge), each run in its
// own process, and the same outputs (docs/benchmark.md).
#include <iostream>
#include <string>
#include <string_view>

#include <hybrid/bench/configuration.hpp>

#include "../bench/output.hpp"
#include "../bench/sweep.hpp"
#include "bench_request.hpp"
#include "errors.hpp"
#include <hybrid/detail/gcc_false_positives.hpp>

HYBRID_GCC_FALSE_POSITIVES_OFF
namespace hybrid::cli {

template <class D, class Load, class Types>
int bench_main(int argc, char** argv, const std::string& domain, Load load, Types planners, std::string tool = "") {
    if (tool.empty()) tool = domain + "-bench";
    return run_tool(tool, [&] {
        if (argc >= 2 && std::string_view(argv[1]) == "merge") {
            const merge_request m = parse_merge_command_line(argc - 1, argv + 1, tool, false);
            std::vector<std::vector<bench::run_record>> parts;
            for (const auto& dir : m.shards) parts.push_back(bench::read_runs(dir));
            write_bench_outputs(tool, bench::merge_runs(parts), m.out);
            return exit_completed;
        }
        const auto all = bench::configurations<D>(planners);
        bench_help help;
        help.tool = tool;
        for (const auto& c : all) help.configs += (help.configs.empty() ? "configurations: " : ", ") + c.label;
        bench_request r = parse_bench_command_line(argc, argv, help);
        r.options.progress = &std::cerr;
        const auto configs = bench::select(all, r.configs);
        const auto instances = bench::load_instances(r.instance_paths, load);
        write_bench_outputs(tool, bench::sweep(domain, configs, instances, r.options), r.out);
        return exit_completed;
    });
}

} // namespace hybrid::cli
HYBRID_GCC_FALSE_POSITIVES_ON
