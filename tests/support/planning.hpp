#pragma once
// Helpers for the planning tests: the shared instance files and their
// reference counts, and running one strategy spec on a domain through the
// run-time dispatch (dispatch.hpp), with the plans as canonical strings.
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <hybrid/dispatch.hpp>

namespace test_support {

inline std::string shared(const std::string& relative) { return std::string(HYBRID_SHARED_DIR) + "/" + relative; }

inline nlohmann::json read_json(const std::string& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in);
}

/// The instance files of a folder of shared/instances whose `domain` is `domain`, sorted.
inline std::vector<std::string> instance_files(const std::string& folder, const std::string& domain) {
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(shared("instances/" + folder))) {
        if (e.path().extension() != ".json" || e.path().filename() == "expected.json") continue;
        if (read_json(e.path().string()).value("domain", "") == domain) files.push_back(e.path().string());
    }
    std::sort(files.begin(), files.end());
    return files;
}

inline std::string stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

/// The reference entry of an instance: instances/<folder>/expected.json, or
/// instances/expected.json for the public folders.
inline nlohmann::json expected(const std::string& path) {
    auto dir = std::filesystem::path(path).parent_path();
    auto local = dir / "expected.json";
    auto file = std::filesystem::exists(local) ? local : dir.parent_path() / "expected.json";
    return read_json(file.string()).at(stem(path));
}

/// What one run gives, with the plans as canonical strings.
struct run_result {
    std::vector<std::string> plans;  ///< in the order found
    hybrid::statistics stats;
    std::vector<std::string> invalid;  ///< plans the independent validator rejects, with the reason
    std::set<std::string> plan_set() const { return {plans.begin(), plans.end()}; }
};

/// Solves `in` with the planner that `spec` names (e.g. "leg=pre,bal=int") and
/// validates every plan it returns.
template <class D>
run_result run_spec(const typename D::instance& in, const std::string& spec, hybrid::solve_options opt) {
    auto choices = hybrid::parse_strategy_spec(spec, hybrid::check_names<D>());
    return hybrid::with_planner<D>(choices, [&]<class P>(P*) {
        P planner(in);
        auto r = planner.solve(opt);
        run_result out;
        out.stats = r.stats;
        for (const auto& p : r.plans) {
            out.plans.push_back(hybrid::canonical(planner.problem(), p));
            if (auto why = planner.validate(p)) out.invalid.push_back(out.plans.back() + ": " + *why);
        }
        return out;
    });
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
