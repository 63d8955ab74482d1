#pragma once
// The files of a benchmark directory: runs.jsonl, runs.csv, tables.md and the
// plots. Each text file is written to a temporary name and renamed, so that a
// reader never sees half a file; runs.jsonl is read back for `merge`.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <hybrid/error.hpp>

#include "plots.hpp"
#include "record.hpp"
#include "tables.hpp"
#include <hybrid/detail/gcc_false_positives.hpp>

HYBRID_GCC_FALSE_POSITIVES_OFF
namespace hybrid::bench {

inline void write_atomically(const std::string& path, const std::string& text) {
    const std::string tmp = path + ".tmp";
    {
        std::ofstream f(tmp, std::ios::binary);
        f << text;
        f.flush();
        if (!f) throw input_error("cannot write " + tmp);
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) throw input_error("cannot rename " + tmp + " to " + path);
}

/// Writes all outputs into dir (created if needed). Returns false if the plots could not be drawn.
inline bool write_outputs(const std::vector<run_record>& records, const std::string& dir) {
    std::filesystem::create_directories(dir);
    std::string jsonl, csv = csv_header();
    for (const auto& r : records) {
        jsonl += to_json_line(r) + "\n";
        csv += csv_row(r);
    }
    write_atomically(dir + "/runs.jsonl", jsonl);
    write_atomically(dir + "/runs.csv", csv);
    write_atomically(dir + "/tables.md", markdown_tables(records));
    return records.empty() || write_plots(records, dir);
}

/// The records of dir/runs.jsonl; errors name the file and line.
inline std::vector<run_record> read_runs(const std::string& dir) {
    const std::string path = dir + "/runs.jsonl";
    std::ifstream f(path);
    if (!f) throw input_error(path + ": cannot open");
    std::vector<run_record> out;
    std::string line;
    for (int n = 1; std::getline(f, line); ++n)
        if (!line.empty()) out.push_back(record_from_json(line, path + ":" + std::to_string(n)));
    return out;
}

/// The runs of several shards as one sweep: domains in the order they first
/// appear, runs in sweep order. A run present twice (a shard given twice) is refused.
inline std::vector<run_record> merge_runs(const std::vector<std::vector<run_record>>& shards) {
    std::vector<run_record> out;
    std::vector<std::string> domains;
    for (const auto& shard : shards)
        for (const auto& r : shard) {
            out.push_back(r);
            if (std::find(domains.begin(), domains.end(), r.domain) == domains.end()) domains.push_back(r.domain);
        }
    auto rank = [&](const run_record& r) {
        return std::pair(std::find(domains.begin(), domains.end(), r.domain) - domains.begin(), r.run);
    };
    std::sort(out.begin(), out.end(), [&](const auto& a, const auto& b) { return rank(a) < rank(b); });
    for (std::size_t i = 1; i < out.size(); ++i)
        if (rank(out[i]) == rank(out[i - 1]))
            throw usage_error("merge: run " + std::to_string(out[i].run) + " of " + out[i].domain +
                              " appears twice (the same shard given twice?)");
    return out;
}

} // namespace hybrid::bench
HYBRID_GCC_FALSE_POSITIVES_ON
