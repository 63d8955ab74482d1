#pragma once
// Helpers for the planning tests: the shipped instance files and their
// reference counts, and running one strategy spec on a domain through the
// run-time dispatch (dispatch.hpp), with the plans as canonical strings. A test
// of an example domain includes its planners.hpp, so that the domain's planners
// are compiled once (examples/CMakeLists.txt), not in every test.
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <hybrid/dispatch.hpp>

#include "data.hpp"

namespace test_support {

inline nlohmann::json read_json(const std::string& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in);
}

/// The instance files of `folder` whose `domain` is `domain`, sorted.
inline std::vector<std::string> instance_files(const std::string& folder, const std::string& domain) {
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(folder)) {
        if (e.path().extension() != ".json" || e.path().filename() == "expected.json") continue;
        if (read_json(e.path().string()).value("domain", "") == domain) files.push_back(e.path().string());
    }
    std::sort(files.begin(), files.end());
    return files;
}

inline std::string stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

/// The reference entry of a shipped instance, by its name: expected.json (the
/// public instances), slack/expected.json or tiny/expected.json.
inline nlohmann::json expected(const std::string& path) {
    for (const char* file : {"expected.json", "slack/expected.json", "tiny/expected.json"}) {
        auto entries = read_json(reference_file(file));
        if (entries.contains(stem(path))) return entries.at(stem(path));
    }
    throw std::runtime_error("no reference entry for " + path);
}

/// Which checks a spec's choices check, one flag per check in the domain's order: the
/// specs with the same flags have the same plans, whatever their strategies.
inline std::vector<bool> checked_checks(const std::vector<hybrid::strategy_choice>& choices) {
    std::vector<bool> checked;
    for (const auto& c : choices) checked.push_back(c.kind != hybrid::strategy_kind::none);
    return checked;
}

/// What one run gives, with the plans as canonical strings.
struct run_result {
    std::vector<std::string> plans; ///< in the order found
    hybrid::statistics stats;
    std::vector<std::string> invalid; ///< plans the independent validator rejects, with the reason
    std::set<std::string> plan_set() const { return {plans.begin(), plans.end()}; }
};

/// Solves `in` with the planner that `spec` names (e.g. "leg=pre,bal=int") and
/// validates every plan it returns.
template <class D>
run_result run_spec(const typename D::instance& in, const std::string& spec, hybrid::solve_options opt) {
    const auto planner = hybrid::make_planner<D>(in, hybrid::parse_strategy_spec(spec, hybrid::check_names<D>()));
    auto r = planner->solve(opt);
    run_result out;
    out.stats = r.stats;
    for (const auto& p : r.plans) {
        out.plans.push_back(hybrid::canonical(planner->problem(), p));
        if (auto why = planner->validate(p)) out.invalid.push_back(out.plans.back() + ": " + *why);
    }
    return out;
}

/// Every spec that gives each check of D one of the eight strategy names.
template <class D> std::vector<std::string> all_specs() {
    auto names = hybrid::check_names<D>();
    std::vector<std::string> specs{""};
    for (const auto& check : names) {
        std::vector<std::string> next;
        for (const auto& s : specs)
            for (auto strategy : hybrid::strategy_names)
                next.push_back(s + (s.empty() ? "" : ",") + check + "=" + std::string(strategy));
        specs = std::move(next);
    }
    return specs;
}

} // namespace test_support
