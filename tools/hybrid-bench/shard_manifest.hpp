#pragma once
// shard.json: what a sweep's output folder says of itself, so that `merge` can
// tell the shards of one sweep from those of another and notice a shard that is
// missing. The sweep's identity is a hash of what decides its runs and their
// results: the domain, each instance's name and file content, the
// configurations in order, the modes and the limits (not --jobs, not the shard,
// not the paths, so a cluster's shards and a local run of the same sweep agree).
// The file is written after runs.jsonl: a folder without it holds no finished shard.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <hybrid_tools/bench/output.hpp>
#include <hybrid_tools/bench/sweep.hpp>
#include <hybrid/error.hpp>

namespace hybrid_bench {

/// One sweep, named by the hash of its request.
struct sweep_identity {
    std::string id; ///< 16 hex digits
    std::string domain;
    std::string description; ///< for messages: "legged, 2 instances x 3 configurations, timeout 30 s"
    std::size_t runs = 0;    ///< runs of the whole sweep
};

/// What shard.json holds.
struct shard_manifest {
    sweep_identity sweep;
    unsigned shard_index = 0, shard_count = 1;
    std::size_t shard_runs = 0; ///< runs this shard owns
};

namespace detail {
inline std::uint64_t fnv1a(std::uint64_t h, const std::string& bytes) {
    for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ULL;
    return h;
}
inline std::string read_bytes(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw hybrid::input_error(path + ": cannot open");
    return {std::istreambuf_iterator<char>(f), {}};
}
inline std::string instance_name(const std::string& path) { return std::filesystem::path(path).stem().string(); }
} // namespace detail

inline sweep_identity identify_sweep(const std::string& domain, const std::vector<std::string>& instance_paths,
                                     const std::vector<std::string>& config_labels,
                                     const hybrid::bench::sweep_options& opt) {
    nlohmann::ordered_json request;
    request["domain"] = domain;
    request["instances"] = nlohmann::ordered_json::array();
    for (const auto& p : instance_paths) {
        char digest[17];
        std::snprintf(digest, sizeof digest, "%016llx",
                      static_cast<unsigned long long>(detail::fnv1a(0xcbf29ce484222325ULL, detail::read_bytes(p))));
        request["instances"].push_back({detail::instance_name(p), digest});
    }
    request["configs"] = config_labels;
    std::vector<std::string> modes;
    for (auto m : opt.modes) modes.push_back(hybrid::bench::mode_name(m));
    request["modes"] = modes;
    request["timeout"] = opt.timeout;
    request["max_plans"] = opt.max_plans;
    request["memory_mb"] = opt.memory_mb;
    request["kill_grace"] = opt.kill_grace;

    sweep_identity s;
    char id[17];
    std::snprintf(id, sizeof id, "%016llx",
                  static_cast<unsigned long long>(detail::fnv1a(0xcbf29ce484222325ULL, request.dump())));
    s.id = id;
    s.domain = domain;
    s.runs = instance_paths.size() * config_labels.size() * opt.modes.size();
    char limits[96];
    std::snprintf(limits, sizeof limits, ", timeout %g s, max-plans %llu", opt.timeout,
                  static_cast<unsigned long long>(opt.max_plans));
    s.description = domain + ", " + std::to_string(instance_paths.size()) + " instances x " +
                    std::to_string(config_labels.size()) + " configurations" + limits;
    return s;
}

inline std::size_t shard_run_count(std::size_t runs, unsigned index, unsigned count) {
    return runs > index ? (runs - index + count - 1) / count : 0;
}

inline void write_manifest(const std::string& dir, const shard_manifest& m) {
    nlohmann::ordered_json j;
    j["sweep"] = m.sweep.id;
    j["domain"] = m.sweep.domain;
    j["description"] = m.sweep.description;
    j["runs"] = m.sweep.runs;
    j["shard"] = m.shard_index;
    j["shards"] = m.shard_count;
    j["shard_runs"] = m.shard_runs;
    hybrid::bench::write_atomically(dir + "/shard.json", j.dump(2) + "\n");
}

/// The manifest of dir; throws input_error naming the folder when it has none or a bad one.
inline shard_manifest read_manifest(const std::string& dir) {
    const std::string path = dir + "/shard.json";
    if (!std::filesystem::exists(path))
        throw hybrid::input_error(dir + ": no shard.json, so no finished shard there (the shard failed, is still "
                                        "running, or the folder was written by an older hybrid-bench)");
    try {
        const auto j = nlohmann::json::parse(detail::read_bytes(path));
        shard_manifest m;
        m.sweep.id = j.at("sweep").get<std::string>();
        m.sweep.domain = j.at("domain").get<std::string>();
        m.sweep.description = j.at("description").get<std::string>();
        m.sweep.runs = j.at("runs").get<std::size_t>();
        m.shard_index = j.at("shard").get<unsigned>();
        m.shard_count = j.at("shards").get<unsigned>();
        m.shard_runs = j.at("shard_runs").get<std::size_t>();
        if (m.shard_count == 0 || m.shard_index >= m.shard_count) throw hybrid::input_error("shard index out of range");
        return m;
    } catch (const std::exception& e) {
        throw hybrid::input_error(path + ": not a shard manifest (" + e.what() + ")");
    }
}

/// The runs of the shard folders as whole sweeps (one per domain, each complete),
/// refusing shards of two different sweeps of one domain, a shard given twice,
/// a shard whose runs.jsonl does not hold its runs, and a missing shard. With
/// `partial`, missing shards (and folders without a finished shard) are named on
/// `warn` and the runs that are there are merged.
inline std::vector<hybrid::bench::run_record> merge_shards(const std::vector<std::string>& dirs, bool partial,
                                                           std::ostream& warn) {
    struct sweep_parts {
        shard_manifest first;
        std::string first_dir;
        std::map<unsigned, std::string> shards; // index -> folder
    };
    std::map<std::string, sweep_parts> sweeps;    // id -> its shards
    std::map<std::string, std::string> of_domain; // domain -> the id of its sweep
    std::vector<std::vector<hybrid::bench::run_record>> parts;
    for (const auto& dir : dirs) {
        shard_manifest m;
        try {
            m = read_manifest(dir);
        } catch (const hybrid::input_error& e) {
            if (!partial)
                throw hybrid::usage_error(std::string("merge: ") + e.what() +
                                          "; --partial merges the shards that are there");
            warn << "hybrid-bench merge: skipping " << e.what() << "\n";
            continue;
        }
        auto records = hybrid::bench::read_runs(dir);
        if (records.size() != m.shard_runs)
            throw hybrid::usage_error("merge: " + dir + " holds " + std::to_string(records.size()) +
                                      " runs, its shard.json says " + std::to_string(m.shard_runs));
        auto [d, new_domain] = of_domain.emplace(m.sweep.domain, m.sweep.id);
        if (!new_domain && d->second != m.sweep.id) {
            const auto& other = sweeps.at(d->second);
            throw hybrid::usage_error("merge: " + dir + " and " + other.first_dir +
                                      " are shards of different sweeps (" + m.sweep.id + ": " + m.sweep.description +
                                      "; " + other.first.sweep.id + ": " + other.first.sweep.description + ")");
        }
        auto [s, new_sweep] = sweeps.try_emplace(m.sweep.id, sweep_parts{m, dir, {}});
        if (s->second.first.shard_count != m.shard_count)
            throw hybrid::usage_error("merge: " + dir + " is shard " + std::to_string(m.shard_index) + "/" +
                                      std::to_string(m.shard_count) + " but " + s->second.first_dir + " is one of " +
                                      std::to_string(s->second.first.shard_count) + " shards of the same sweep");
        auto [slot, fresh] = s->second.shards.emplace(m.shard_index, dir);
        if (!fresh)
            throw hybrid::usage_error("merge: shard " + std::to_string(m.shard_index) + "/" +
                                      std::to_string(m.shard_count) + " given twice (" + slot->second + " and " + dir +
                                      ")");
        parts.push_back(std::move(records));
    }
    for (const auto& [id, s] : sweeps) {
        std::string missing;
        for (unsigned i = 0; i < s.first.shard_count; ++i)
            if (!s.shards.count(i)) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
        if (missing.empty()) continue;
        const std::string what = "sweep " + id + " (" + s.first.sweep.description + ") lacks shard(s) " + missing +
                                 " of " + std::to_string(s.first.shard_count);
        if (!partial) throw hybrid::usage_error("merge: " + what + "; --partial merges the shards that are there");
        warn << "hybrid-bench merge: " << what << "; merging the others\n";
    }
    if (parts.empty()) throw hybrid::usage_error("merge: no finished shard among the folders given");
    return hybrid::bench::merge_runs(parts);
}

} // namespace hybrid_bench
