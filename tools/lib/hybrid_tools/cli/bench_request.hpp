#pragma once
// The command line of a benchmark tool (hybrid-bench, or bench_main for a
// user's domain), parsed into a bench_request: which instances, which
// configurations, the limits of each run, the output folder.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "../bench/output.hpp"
#include "../bench/sweep.hpp"
#include "command_line.hpp"
#include "errors.hpp"
#include <hybrid/detail/gcc_false_positives.hpp>

HYBRID_GCC_FALSE_POSITIVES_OFF
namespace hybrid::cli {

struct bench_request {
    std::vector<std::string> instance_paths; ///< the files, folders expanded
    std::vector<std::string> configs;        ///< labels; empty: all of the domain
    std::string domain;                      ///< --domain, when the tool asks for it
    std::string out;                         ///< --out DIR
    bool dry_run = false;
    bench::sweep_options options;
};

/// What --help says of the tool.
struct bench_help {
    std::string tool = "hybrid-bench";
    std::string domains;  ///< "legged|manipulation": the tool has --domain; empty: one domain, no --domain
    std::string configs;  ///< the configuration labels, listed after the options
    bool dry_run = false; ///< --dry-run is offered
};

/// The instance files PATH names: itself, or the *.json files of the folder, sorted.
inline std::vector<std::string> instance_files(const std::string& path) {
    namespace fs = std::filesystem;
    if (!fs::exists(path)) throw command_line_error("--instances: " + path + " does not exist");
    if (!fs::is_directory(path)) return {path};
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(path))
        if (e.is_regular_file() && e.path().extension() == ".json") out.push_back(e.path().string());
    std::sort(out.begin(), out.end());
    if (out.empty()) throw command_line_error("--instances: no .json file in " + path);
    return out;
}

inline bench_request parse_bench_command_line(int argc, const char* const* argv, const bench_help& help) {
    const std::string domain_usage = help.domains.empty() ? "" : " --domain " + help.domains;
    command_line cl(
        help.tool,
        help.tool + " --instances PATH" + domain_usage +
            " [--configs LIST] [--timeout S] [--max-plans N]\n"
            "           [--memory-limit MB] [--jobs J] [--shard I/N]" +
            (help.dry_run ? " [--dry-run]" : "") + " --out DIR\n       " + help.tool + " merge" +
            (help.dry_run ? " [--partial]" : "") + " --out DIR SHARD_DIR...",
        "Runs each configuration on each instance for FIRST and ALL, each run in a child process of its own, and\n"
        "writes into DIR: runs.jsonl, runs.csv, tables.md (Tables I and II, and per instance) and plots.");
    bench_request r;
    std::vector<std::string> paths;
    std::string configs, timeout, max_plans, memory, jobs, shard;
    cl.values("--instances", paths, "PATH",
              "an instance file, or a folder whose *.json files are instances (repeatable)");
    if (!help.domains.empty()) cl.value("--domain", r.domain, "NAME", "the domain: " + help.domains);
    cl.value("--configs", configs, "LIST", "comma-separated configuration labels (default: all of the domain)");
    cl.value("--timeout", timeout, "S", "seconds per run (default 60; 0: none)");
    cl.value("--max-plans", max_plans, "N", "the cap of ALL (default 10000)");
    cl.value("--memory-limit", memory, "MB",
             "address-space limit per run (default: none); a run over it is a memory-out");
    cl.value("--jobs", jobs, "J",
             "runs at once (default 1: runs then do not compete for cores and memory bandwidth, so their times are "
             "comparable; more is faster but noisier)");
    cl.value("--shard", shard, "I/N", "only runs I, I+N, I+2N, ... (0 <= I < N), for job arrays; see merge");
    if (help.dry_run) cl.flag("--dry-run", r.dry_run, "print the sweep's identity and run counts as JSON, run nothing");
    cl.value("--out", r.out, "DIR", "the output folder");
    if (!help.configs.empty()) cl.footer(help.configs);
    cl.parse(argc, argv);

    for (const auto& p : paths) {
        auto files = instance_files(p);
        r.instance_paths.insert(r.instance_paths.end(), files.begin(), files.end());
    }
    r.configs = split_list(configs);
    if (!timeout.empty()) {
        r.options.timeout = number<double>("--timeout", timeout, "a non-negative number of seconds");
        if (r.options.timeout < 0)
            throw command_line_error("--timeout expects a non-negative number of seconds, not '" + timeout + "'");
    }
    if (!max_plans.empty())
        r.options.max_plans = number<std::uint64_t>("--max-plans", max_plans, "a non-negative integer");
    if (!memory.empty()) r.options.memory_mb = number<std::size_t>("--memory-limit", memory, "a number of megabytes");
    if (!jobs.empty()) r.options.jobs = number<unsigned>("--jobs", jobs, "a positive integer");
    if (!shard.empty()) {
        const auto slash = shard.find('/');
        if (slash == std::string::npos) throw command_line_error("--shard expects I/N, not '" + shard + "'");
        r.options.shard_index = number<unsigned>("--shard", shard.substr(0, slash), "I/N");
        r.options.shard_count = number<unsigned>("--shard", shard.substr(slash + 1), "I/N");
    }
    if (r.instance_paths.empty()) throw command_line_error("--instances PATH is required");
    if (r.out.empty() && !r.dry_run) throw command_line_error("--out DIR is required");
    return r;
}

/// The merge command's line: its output folder and the shards' folders.
struct merge_request {
    std::string out;
    std::vector<std::string> shards;
    bool partial = false;
};

inline merge_request parse_merge_command_line(int argc, const char* const* argv, const std::string& tool,
                                              bool partial) {
    command_line cl(tool + " merge", tool + " merge" + (partial ? " [--partial]" : "") + " --out DIR SHARD_DIR...",
                    "Combines the output folders of shards (--shard I/N) into the tables of the whole sweep.");
    merge_request r;
    cl.value("--out", r.out, "DIR", "the output folder");
    if (partial)
        cl.flag("--partial", r.partial, "merge the shards that are there; without it a missing shard is an error");
    cl.operands("SHARD_DIR", r.shards, "the shards' output folders");
    cl.parse(argc, argv);
    if (r.out.empty() || r.shards.empty())
        throw command_line_error("merge: needs --out DIR and at least one SHARD_DIR");
    return r;
}

/// Writes the outputs and says so on stderr; a missing gnuplot is a note, not a failure.
inline void write_bench_outputs(const std::string& tool, const std::vector<bench::run_record>& records,
                                const std::string& out) {
    if (!bench::write_outputs(records, out))
        std::cerr << tool << ": the plots could not be drawn (is gnuplot installed? see " << out << "/plots.log)\n";
    std::cerr << tool << ": " << records.size() << " runs written to " << out << "\n";
}

} // namespace hybrid::cli
HYBRID_GCC_FALSE_POSITIVES_ON
