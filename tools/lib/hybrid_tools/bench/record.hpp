#pragma once
// One benchmark run and its statistics, as a JSON line (runs.jsonl) and a CSV
// row (runs.csv). The statistics fields keep the names of DESIGN.md; the
// JSON is read back strictly (a missing or mistyped field is an error).
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

#include <hybrid/error.hpp>
#include <hybrid/stats.hpp>
#include <hybrid/strategy/options.hpp>
#include <hybrid/detail/gcc_false_positives.hpp>

HYBRID_GCC_FALSE_POSITIVES_OFF
namespace hybrid::bench {

/// How a run ended.
enum class run_status { ok, timeout, memory_out, error };

inline const char* status_name(run_status s) {
    static const char* names[] = {"ok", "timeout", "memory_out", "error"};
    return names[static_cast<int>(s)];
}

inline const char* mode_name(mode m) { return m == mode::first ? "first" : "all"; }

struct run_record {
    std::size_t run = 0; ///< position in the whole sweep (before sharding)
    std::string instance, domain;
    std::string config;   ///< the label, e.g. "PRE+INT"
    std::string strategy; ///< the SPEC, e.g. "leg=pre,bal=int"
    hybrid::mode mode = mode::first;
    double timeout = 0; ///< the run's time limit (s), 0 = none
    std::uint64_t max_plans = 0;
    run_status status = run_status::ok;
    std::string error; ///< why, when status is error
    statistics stats;
    /// Stopped by the time or the memory limit (what the tables count in brackets).
    bool stopped() const { return status == run_status::timeout || status == run_status::memory_out; }
    /// An ALL run that stopped at max_plans: its plan count is a lower bound, not the total.
    bool capped() const {
        return status == run_status::ok && mode == mode::all && max_plans > 0 && stats.plans >= max_plans;
    }
};

/// The JSON of the benchmark files: members in the order written.
using json = nlohmann::ordered_json;

/// The statistics as one JSON object (what a child sends to the parent).
inline json to_json(const statistics& s) {
    json checks = json::array();
    for (const auto& c : s.checks)
        checks.push_back({{"name", c.name},
                          {"strategy", c.strategy},
                          {"count", c.count},
                          {"cache_hits", c.cache_hits},
                          {"seconds", c.seconds},
                          {"nogoods", c.nogoods}});
    return {{"time_first", s.time_first},
            {"time_all", s.time_all},
            {"ll_time", s.ll_time},
            {"ll_count", s.ll_count},
            {"checks", std::move(checks)},
            {"infeasible_first", s.infeasible_first},
            {"infeasible_all", s.infeasible_all},
            {"plans", s.plans},
            {"feasible_pct", s.feasible_pct},
            {"peak_rss_mb", s.peak_rss_mb},
            {"timed_out", s.timed_out},
            {"horizon", s.horizon},
            {"encode_seconds", s.encode_seconds},
            {"precompute_seconds", s.precompute_seconds},
            {"solves", s.solves},
            {"restarts", s.restarts},
            {"decisions", s.decisions},
            {"conflicts", s.conflicts},
            {"propagations", s.propagations},
            {"variables", s.variables},
            {"clauses", s.clauses}};
}

/// Parses one line of JSON; `where` names it in the error.
inline json parse_json(const std::string& line, const std::string& where) {
    try {
        return json::parse(line);
    } catch (const json::parse_error& e) {
        throw input_error(where + ": not JSON: " + e.what());
    }
}

/// The field `key` of the object `j` as a T, strictly: a missing field, or one of
/// another type, is an error naming it. A double written as null (not finite) is NaN.
template <class T> T json_field(const json& j, const std::string& key, const std::string& where) {
    if (!j.is_object()) throw input_error(where + ": expected a JSON object, got " + j.dump());
    const auto it = j.find(key);
    if (it == j.end()) throw input_error(where + ": field '" + key + "' is missing");
    auto wrong = [&](const char* expected) {
        return input_error(where + ": field '" + key + "' is not " + expected + ": " + it->dump());
    };
    if constexpr (std::is_same_v<T, std::string>) {
        if (!it->is_string()) throw wrong("a string");
        return it->template get<std::string>();
    } else if constexpr (std::is_same_v<T, bool>) {
        if (!it->is_boolean()) throw wrong("a boolean");
        return it->template get<bool>();
    } else if constexpr (std::is_floating_point_v<T>) {
        if (it->is_null()) return std::numeric_limits<T>::quiet_NaN();
        if (!it->is_number()) throw wrong("a number");
        return it->template get<T>();
    } else if constexpr (std::is_unsigned_v<T>) {
        if (!it->is_number_unsigned()) throw wrong("a non-negative integer");
        return it->template get<T>();
    } else {
        if (!it->is_number_integer()) throw wrong("an integer");
        const auto x = it->template get<std::int64_t>();
        if (x < std::numeric_limits<T>::min() || x > std::numeric_limits<T>::max()) throw wrong("in range");
        return static_cast<T>(x);
    }
}

inline statistics statistics_from_json(const json& t, const std::string& where) {
    statistics s;
    s.time_first = json_field<double>(t, "time_first", where);
    s.time_all = json_field<double>(t, "time_all", where);
    s.ll_time = json_field<double>(t, "ll_time", where);
    s.ll_count = json_field<std::uint64_t>(t, "ll_count", where);
    if (t.contains("checks")) {
        const json& checks = t["checks"];
        if (!checks.is_array()) throw input_error(where + ": field 'checks' is not an array");
        for (const auto& c : checks)
            s.checks.push_back(
                {json_field<std::string>(c, "name", where), json_field<std::string>(c, "strategy", where),
                 json_field<std::uint64_t>(c, "count", where), json_field<std::uint64_t>(c, "cache_hits", where),
                 json_field<double>(c, "seconds", where), json_field<std::uint64_t>(c, "nogoods", where)});
    }
    s.infeasible_first = json_field<std::uint64_t>(t, "infeasible_first", where);
    s.infeasible_all = json_field<std::uint64_t>(t, "infeasible_all", where);
    s.plans = json_field<std::uint64_t>(t, "plans", where);
    s.feasible_pct = json_field<double>(t, "feasible_pct", where);
    s.peak_rss_mb = json_field<double>(t, "peak_rss_mb", where);
    s.timed_out = json_field<bool>(t, "timed_out", where);
    s.horizon = json_field<int>(t, "horizon", where);
    s.encode_seconds = json_field<double>(t, "encode_seconds", where);
    s.precompute_seconds = json_field<double>(t, "precompute_seconds", where);
    s.solves = json_field<std::uint64_t>(t, "solves", where);
    s.restarts = json_field<std::uint64_t>(t, "restarts", where);
    s.decisions = json_field<std::uint64_t>(t, "decisions", where);
    s.conflicts = json_field<std::uint64_t>(t, "conflicts", where);
    s.propagations = json_field<std::uint64_t>(t, "propagations", where);
    s.variables = json_field<std::uint64_t>(t, "variables", where);
    s.clauses = json_field<std::uint64_t>(t, "clauses", where);
    return s;
}

/// One line of runs.jsonl: the run's identity, then the statistics fields.
inline std::string to_json_line(const run_record& r) {
    json line = {{"run", r.run},         {"instance", r.instance},   {"domain", r.domain},
                 {"config", r.config},   {"strategy", r.strategy},   {"mode", mode_name(r.mode)},
                 {"timeout", r.timeout}, {"max_plans", r.max_plans}, {"status", status_name(r.status)}};
    if (r.status == run_status::error) line["error"] = r.error;
    line["capped"] = r.capped(); // derived, for readers of the file; not read back
    json stats = to_json(r.stats);
    for (auto& [key, value] : stats.items()) line[key] = std::move(value);
    return line.dump();
}

inline run_record record_from_json(const std::string& text, const std::string& where) {
    const json t = parse_json(text, where);
    run_record r;
    r.run = json_field<std::size_t>(t, "run", where);
    r.instance = json_field<std::string>(t, "instance", where);
    r.domain = json_field<std::string>(t, "domain", where);
    r.config = json_field<std::string>(t, "config", where);
    r.strategy = json_field<std::string>(t, "strategy", where);
    const auto m = json_field<std::string>(t, "mode", where);
    if (m != "first" && m != "all") throw input_error(where + ": field 'mode' must be first or all, not '" + m + "'");
    r.mode = m == "first" ? mode::first : mode::all;
    r.timeout = json_field<double>(t, "timeout", where);
    r.max_plans = json_field<std::uint64_t>(t, "max_plans", where);
    const auto s = json_field<std::string>(t, "status", where);
    int k = 0;
    while (k < 4 && s != status_name(static_cast<run_status>(k))) ++k;
    if (k == 4) throw input_error(where + ": field 'status' is not ok, timeout, memory_out or error: '" + s + "'");
    r.status = static_cast<run_status>(k);
    if (r.status == run_status::error) r.error = json_field<std::string>(t, "error", where);
    r.stats = statistics_from_json(t, where);
    return r;
}

inline std::string csv_header() {
    return "run,instance,domain,config,strategy,mode,status,timeout,max_plans,time_first,time_all,ll_time,ll_count,"
           "infeasible_first,infeasible_all,plans,feasible_pct,peak_rss_mb,timed_out,horizon\n";
}

inline std::string csv_row(const run_record& r) {
    auto field = [](const std::string& s) { // RFC 4180: quote a field with a comma or a quote, double its quotes
        if (s.find_first_of(",\"") == std::string::npos) return s;
        std::string out = "\"";
        for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
        return out + "\"";
    };
    auto num = [](double x) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.6g", x);
        return std::string(buf);
    };
    const auto& s = r.stats;
    return std::to_string(r.run) + "," + field(r.instance) + "," + field(r.domain) + "," + field(r.config) + "," +
           field(r.strategy) + "," + mode_name(r.mode) + "," + status_name(r.status) + "," + num(r.timeout) + "," +
           std::to_string(r.max_plans) + "," + num(s.time_first) + "," + num(s.time_all) + "," + num(s.ll_time) + "," +
           std::to_string(s.ll_count) + "," + std::to_string(s.infeasible_first) + "," +
           std::to_string(s.infeasible_all) + "," + std::to_string(s.plans) + "," + num(s.feasible_pct) + "," +
           num(s.peak_rss_mb) + "," + (s.timed_out ? "true" : "false") + "," + std::to_string(s.horizon) + "\n";
}

} // namespace hybrid::bench
HYBRID_GCC_FALSE_POSITIVES_ON
