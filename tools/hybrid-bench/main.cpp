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
// Progress goes to stderr. Bad input: a message on stderr, exit code 1.
#include <algorithm>
#include <charconv>
#include <filesystem>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include <hybrid_tools/bench/output.hpp>

#include "hybrid-bench/shard_manifest.hpp"
#include "hybrid-bench/sweep_request.hpp"

namespace {

using hybrid::usage_error;

std::string join(const std::vector<std::string>& v) {
    std::string out;
    for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
    return out;
}

void print_usage(std::ostream& out) {
    out << "usage: hybrid-bench --instances PATH --domain legged|manipulation [--configs LIST] [--timeout S]\n"
           "                    [--max-plans N] [--memory-limit MB] [--jobs J] [--shard I/N] [--dry-run] --out DIR\n"
           "       hybrid-bench merge [--partial] --out DIR SHARD_DIR...\n\n"
           "  --instances PATH   an instance file, or a folder whose *.json files are instances (repeatable)\n"
           "  --configs LIST     comma-separated configuration labels (default: all of the domain)\n"
           "  --timeout S        seconds per run (default 60; 0: none)\n"
           "  --max-plans N      the cap of ALL (default 10000)\n"
           "  --memory-limit MB  address-space limit per run (default: none); a run over it is a memory-out\n"
           "  --jobs J           runs at once (default 1: runs then do not compete for cores and memory\n"
           "                     bandwidth, so their times are comparable; more is faster but noisier)\n"
           "  --shard I/N        only runs I, I+N, I+2N, ... (0 <= I < N), for job arrays; see merge\n"
           "  --dry-run          print the sweep's identity and run counts as JSON, run nothing\n"
           "  merge --partial    merge the shards that are there; without it a missing shard is an error\n\n"
           "configurations (legged):       "
        << join(hybrid_bench::legged_configs()) << "\nconfigurations (manipulation): " << join(hybrid_bench::manipulation_configs())
        << "\n";
}

template <class T> T parse_number(std::string_view option, std::string_view text) {
    T value{};
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc{} || end != text.data() + text.size() || value < T{})
        throw usage_error(std::string(option) + ": '" + std::string(text) + "' is not a non-negative number");
    return value;
}

std::vector<std::string> split(std::string_view text) {
    std::vector<std::string> out;
    std::size_t pos = 0;
    while (pos <= text.size()) {
        auto end = std::min(text.find(',', pos), text.size());
        if (end > pos) out.emplace_back(text.substr(pos, end - pos));
        pos = end + 1;
    }
    return out;
}

/// The instance files PATH names: itself, or the *.json files of the folder, sorted.
std::vector<std::string> instance_files(const std::string& path) {
    namespace fs = std::filesystem;
    if (!fs::exists(path)) throw usage_error("--instances: " + path + " does not exist");
    if (!fs::is_directory(path)) return {path};
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(path))
        if (e.is_regular_file() && e.path().extension() == ".json") out.push_back(e.path().string());
    std::sort(out.begin(), out.end());
    if (out.empty()) throw usage_error("--instances: no .json file in " + path);
    return out;
}

void write(const std::vector<hybrid::bench::run_record>& records, const std::string& out) {
    if (!hybrid::bench::write_outputs(records, out))
        std::cerr << "hybrid-bench: the plots could not be drawn (is gnuplot installed? see " << out << "/plots.log)\n";
    std::cerr << "hybrid-bench: " << records.size() << " runs written to " << out << "\n";
}

int merge(int argc, char** argv) {
    std::string out;
    std::vector<std::string> shards;
    bool partial = false;
    for (int i = 2; i < argc; ++i) {
        std::string_view a = argv[i];
        if (a == "--out" && i + 1 < argc) out = argv[++i];
        else if (a == "--partial") partial = true;
        else if (a.starts_with("--")) throw usage_error("merge: unknown option " + std::string(a));
        else shards.emplace_back(a);
    }
    if (out.empty() || shards.empty()) throw usage_error("merge: needs --out DIR and at least one SHARD_DIR");
    write(hybrid_bench::merge_shards(shards, partial, std::cerr), out);
    return 0;
}

int run(int argc, char** argv) {
    hybrid_bench::sweep_request request;
    std::string domain, out;
    bool dry_run = false;
    request.options.progress = &std::cerr;
    for (int i = 1; i < argc; ++i) {
        std::string_view a = argv[i];
        if (a == "--help" || a == "-h") {
            print_usage(std::cout);
            return 0;
        }
        if (a == "--dry-run") {
            dry_run = true;
            continue;
        }
        if (i + 1 >= argc) throw usage_error(std::string(a) + ": unknown option, or its value is missing");
        std::string_view v = argv[++i];
        if (a == "--instances") {
            auto files = instance_files(std::string(v));
            request.instance_paths.insert(request.instance_paths.end(), files.begin(), files.end());
        } else if (a == "--domain") domain = v;
        else if (a == "--configs") request.configs = split(v);
        else if (a == "--timeout") request.options.timeout = parse_number<double>(a, v);
        else if (a == "--max-plans") request.options.max_plans = parse_number<std::uint64_t>(a, v);
        else if (a == "--memory-limit") request.options.memory_mb = parse_number<std::size_t>(a, v);
        else if (a == "--jobs") request.options.jobs = parse_number<unsigned>(a, v);
        else if (a == "--shard") {
            auto slash = v.find('/');
            if (slash == std::string_view::npos) throw usage_error("--shard: '" + std::string(v) + "' is not I/N");
            request.options.shard_index = parse_number<unsigned>(a, v.substr(0, slash));
            request.options.shard_count = parse_number<unsigned>(a, v.substr(slash + 1));
        } else if (a == "--out") out = v;
        else throw usage_error("unknown option " + std::string(a));
    }
    if (request.instance_paths.empty()) throw usage_error("--instances PATH is required");
    if (out.empty() && !dry_run) throw usage_error("--out DIR is required");
    if (domain != "legged" && domain != "manipulation")
        throw usage_error("--domain: '" + domain + "' is not legged or manipulation");
    const bool legged = domain == "legged";
    auto labels = request.configs;
    if (labels.empty()) labels = legged ? hybrid_bench::legged_configs() : hybrid_bench::manipulation_configs();
    const hybrid_bench::shard_manifest manifest{
        hybrid_bench::identify_sweep(domain, request.instance_paths, labels, request.options), request.options.shard_index,
        request.options.shard_count, 0};
    if (dry_run) {
        const auto runs = hybrid::bench::plan_runs(request.instance_paths.size(), labels.size(), request.options).size();
        std::cout << "{\"sweep\":\"" << manifest.sweep.id << "\",\"runs\":" << manifest.sweep.runs
                  << ",\"shard_runs\":" << runs << "}\n";
        return 0;
    }
    const auto records = legged ? hybrid_bench::sweep_legged(request) : hybrid_bench::sweep_manipulation(request);
    write(records, out);
    auto done = manifest;
    done.shard_runs = records.size();
    hybrid_bench::write_manifest(out, done);  // last: the mark of a finished shard
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    try {
        if (argc >= 2 && std::string_view(argv[1]) == "merge") return merge(argc, argv);
        return run(argc, argv);
    } catch (const std::exception& e) {
        std::cerr << "hybrid-bench: " << e.what() << "\n";
        if (dynamic_cast<const usage_error*>(&e) && std::string_view(e.what()).find("required") != std::string_view::npos)
            print_usage(std::cerr);
        return 1;
    }
}
