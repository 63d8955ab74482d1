// hybrid-bench --instances PATH --domain legged|manipulation [--configs LIST]
//              [--timeout S] [--max-plans N] [--memory-limit MB] [--jobs J]
//              [--shard I/N] [--dry-run] --out DIR
// hybrid-bench merge [--partial] --out DIR SHARD_DIR...
//
// Runs each configuration on each instance (PATH: a .json file or a folder of
// them; repeatable) for FIRST and ALL, each run in a child process of its own,
// and writes into DIR: runs.jsonl, runs.csv, tables.md (the paper's Tables I
// and II) and plots (PNG and SVG, through gnuplot). `merge` combines the
// outputs of shards (--shard I/N) into the tables of the whole sweep; each
// output folder's shard.json names its sweep and shard (shard_manifest.hpp).
// Progress goes to stderr. Bad input: a message on stderr, exit code 1 (see
// hybrid_tools/cli/errors.hpp for the others).
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include <hybrid_tools/bench/output.hpp>
#include <hybrid_tools/cli/bench_request.hpp>
#include <hybrid_tools/cli/errors.hpp>

#include "hybrid-bench/shard_manifest.hpp"
#include "hybrid-bench/sweep_request.hpp"

namespace {

using hybrid::cli::command_line_error;

std::string join(const std::vector<std::string>& v) {
    std::string out;
    for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
    return out;
}

int merge(int argc, const char* const* argv) {
    const auto m = hybrid::cli::parse_merge_command_line(argc, argv, "hybrid-bench", true);
    hybrid::cli::write_bench_outputs("hybrid-bench", hybrid_bench::merge_shards(m.shards, m.partial, std::cerr), m.out);
    return 0;
}

int run(int argc, const char* const* argv) {
    hybrid::cli::bench_help help;
    help.domains = "legged|manipulation";
    help.dry_run = true;
    help.configs = "configurations (legged):       " + join(hybrid_bench::legged_configs()) +
                   "\nconfigurations (manipulation): " + join(hybrid_bench::manipulation_configs());
    const hybrid::cli::bench_request parsed = hybrid::cli::parse_bench_command_line(argc, argv, help);
    const std::string& domain = parsed.domain;
    const std::string& out = parsed.out;
    const bool dry_run = parsed.dry_run;
    if (domain != "legged" && domain != "manipulation")
        throw command_line_error("--domain expects legged or manipulation, not '" + domain + "'");
    hybrid_bench::sweep_request request{parsed.instance_paths, parsed.configs, parsed.options};
    request.options.progress = &std::cerr;
    const bool legged = domain == "legged";
    auto labels = request.configs;
    if (labels.empty()) labels = legged ? hybrid_bench::legged_configs() : hybrid_bench::manipulation_configs();
    const hybrid_bench::shard_manifest manifest{
        hybrid_bench::identify_sweep(domain, request.instance_paths, labels, request.options),
        request.options.shard_index, request.options.shard_count, 0};
    if (dry_run) {
        const auto runs =
            hybrid::bench::plan_runs(request.instance_paths.size(), labels.size(), request.options).size();
        std::cout << "{\"sweep\":\"" << manifest.sweep.id << "\",\"runs\":" << manifest.sweep.runs
                  << ",\"shard_runs\":" << runs << "}\n";
        return 0;
    }
    const auto records = legged ? hybrid_bench::sweep_legged(request) : hybrid_bench::sweep_manipulation(request);
    hybrid::cli::write_bench_outputs("hybrid-bench", records, out);
    auto done = manifest;
    done.shard_runs = records.size();
    hybrid_bench::write_manifest(out, done); // last: the mark of a finished shard
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    return hybrid::cli::run_tool("hybrid-bench", [&] {
        if (argc >= 2 && std::string_view(argv[1]) == "merge") return merge(argc - 1, argv + 1);
        return run(argc, argv);
    });
}
