// hybrid_tools/bench/sweep.hpp, isolate.hpp, output.hpp: the sweep on the tiny legged
// instances agrees with the planners run in process; runs stopped by time or
// memory are reported as such.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include <boost/hana/tuple.hpp>
#include <boost/hana/type.hpp>
#include <nlohmann/json.hpp>

#include <hybrid_tools/bench.hpp>
#include <hybrid/plan.hpp>

#include "legged/domain.hpp"
#include "legged/load.hpp"
#include "legged/planners.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace sweep_test {
using namespace hybrid;
namespace hana = boost::hana;

namespace {

using filt = planner<legged::domain, Filter<legged::leg_reach>, Filter<legged::balance>>;
using pre_int = planner<legged::domain, Pre<legged::leg_reach>, Interleaved<legged::balance>>;
using pre_int_states =
    planner<legged::domain, search::state_space, Pre<legged::leg_reach>, Interleaved<legged::balance>>;

std::vector<std::string> tiny_legged() {
    std::vector<std::string> out;
    for (int k = 1; k <= 5; ++k)
        out.push_back(std::string(HYBRID_REFERENCE_DIR) + "/tiny/tl-0" + std::to_string(k) + ".json");
    return out;
}

std::string scratch(const std::string& name) {
    auto dir = std::filesystem::temp_directory_path() / ("hybrid-bench-test-" + std::to_string(::getpid())) / name;
    std::filesystem::remove_all(dir);
    return dir.string();
}

/// A stand-in planner that ignores its time limit, for the parent's kill.
struct stuck_planner {
    static strategy::strategy_table strategies() { return filt::strategies(); }
    explicit stuck_planner(const legged::instance&) {}
    solve_result solve(const solve_options&) const {
        for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
    }
};

/// A stand-in planner that allocates without bound, for the memory limit.
struct hungry_planner {
    static strategy::strategy_table strategies() { return pre_int::strategies(); }
    explicit hungry_planner(const legged::instance&) {}
    solve_result solve(const solve_options&) const {
        std::vector<std::vector<char>> hoard;
        for (;;) hoard.emplace_back(std::size_t{64} << 20, 'x');
    }
};

} // namespace

TEST_CASE("a state-space configuration is labelled by its search and counts the plans of the SAT one") {
    const auto configs = bench::configurations<legged::domain>(hana::tuple_t<pre_int, pre_int_states>);
    REQUIRE(configs.size() == 2);
    CHECK(configs[1].label == "PRE+INT/states");
    CHECK(configs[1].spec == configs[0].spec);
    const auto instances = bench::load_instances(tiny_legged(), legged::load_instance);
    bench::sweep_options opt;
    opt.timeout = 30;
    opt.modes = {mode::all};
    const auto records = bench::sweep("legged", configs, instances, opt);
    REQUIRE(records.size() == instances.size() * 2);
    for (const auto& a : records)
        for (const auto& b : records)
            if (a.instance == b.instance && a.config == "PRE+INT" && b.config == "PRE+INT/states") {
                INFO(a.instance);
                CHECK(a.status == bench::run_status::ok);
                CHECK(b.status == bench::run_status::ok);
                CHECK(a.stats.plans == b.stats.plans);
            }
}

TEST_CASE("the sweep writes one well-formed line per run, agreeing with in-process planners") {
    const auto configs = bench::configurations<legged::domain>(hana::tuple_t<filt, bench::labelled<"P+I", pre_int>>);
    REQUIRE(configs.size() == 2);
    CHECK(configs[0].label == "FILT");
    CHECK(configs[1].label == "P+I");
    CHECK(configs[1].spec == "leg=pre,bal=int");
    const auto instances = bench::load_instances(tiny_legged(), legged::load_instance);
    bench::sweep_options opt;
    opt.timeout = 30;
    const auto records = bench::sweep("legged", configs, instances, opt);
    REQUIRE(records.size() == instances.size() * 2 * 2);

    const auto dir = scratch("tiny");
    REQUIRE(bench::write_outputs(records, dir));
    for (auto f :
         {"runs.jsonl", "runs.csv", "tables.md", "legged-time-all.png", "legged-cactus.svg", "legged-check-effort.png"})
        CHECK(std::filesystem::file_size(dir + "/" + f) > 0);

    std::ifstream in(dir + "/runs.jsonl");
    std::string line;
    std::size_t n = 0;
    for (; std::getline(in, line); ++n) {
        const auto j = nlohmann::json::parse(line); // an independent parser
        INFO(line);
        for (auto key : {"instance", "domain", "config", "strategy", "mode", "status", "time_first", "time_all",
                         "ll_time", "ll_count", "checks", "infeasible_first", "infeasible_all", "plans", "feasible_pct",
                         "peak_rss_mb", "timed_out", "horizon"})
            CHECK(j.contains(key));
        CHECK(j["status"] == "ok");
        CHECK(j["timed_out"] == false);
        CHECK(j["peak_rss_mb"].get<double>() > 0);
        CHECK(j["checks"].size() == 2);

        const auto& r = records.at(n);
        CHECK(j["run"] == r.run);
        CHECK(j["run"] == n);
        const auto& inst = instances.at(n / 4).instance;
        const auto m = j["mode"] == "first" ? mode::first : mode::all;
        const solve_options so{.mode = m, .max_plans = opt.max_plans};
        const auto direct = j["config"] == "FILT" ? filt(inst).solve(so) : pre_int(inst).solve(so);
        CHECK(j["instance"] == instances.at(n / 4).name);
        CHECK(j["plans"] == direct.stats.plans);
        CHECK(j["infeasible_first"] == direct.stats.infeasible_first);
        CHECK(j["infeasible_all"] == direct.stats.infeasible_all);
        CHECK(j["ll_count"] == direct.stats.ll_count);
        CHECK((j["time_first"].get<double>() >= 0) == (direct.stats.time_first >= 0));
    }
    CHECK(n == records.size());
    CHECK(bench::read_runs(dir).size() == records.size());
    std::filesystem::remove_all(dir);
}

TEST_CASE("a run that reaches its time limit is reported as a timeout with its partial statistics") {
    const auto configs = bench::configurations<legged::domain>(hana::tuple_t<filt>);
    const auto instances = bench::load_instances({std::string(HYBRID_EXAMPLES_DIR) + "/legged/instances/ll-02.json"},
                                                 legged::load_instance);
    bench::sweep_options opt;
    opt.timeout = 0.2;
    opt.modes = {mode::all};
    const auto records = bench::sweep("legged", configs, instances, opt);
    REQUIRE(records.size() == 1);
    CHECK(records[0].status == bench::run_status::timeout);
    CHECK(records[0].stats.timed_out);
    CHECK(records[0].stats.infeasible_all > 0); // it reported what it had done
    CHECK(records[0].stats.time_all < 2);
}

TEST_CASE("a run that ignores its time limit is killed after the grace period") {
    const auto configs = bench::configurations<legged::domain>(hana::tuple_t<bench::labelled<"STUCK", stuck_planner>>);
    const auto instances = bench::load_instances({tiny_legged().front()}, legged::load_instance);
    bench::sweep_options opt;
    opt.timeout = 0.2;
    opt.kill_grace = 0.3;
    opt.modes = {mode::first};
    const auto start = std::chrono::steady_clock::now();
    const auto records = bench::sweep("legged", configs, instances, opt);
    CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(3));
    REQUIRE(records.size() == 1);
    CHECK(records[0].status == bench::run_status::timeout);
    CHECK(records[0].stats.timed_out);
    CHECK(records[0].stats.time_all >= 0.5);
    CHECK(records[0].stats.time_first == -1);
}

TEST_CASE("a run over its memory limit is reported as a memory-out; the next run is unaffected") {
    const auto configs =
        bench::configurations<legged::domain>(hana::tuple_t<bench::labelled<"HUNGRY", hungry_planner>, filt>);
    const auto instances = bench::load_instances({tiny_legged().front()}, legged::load_instance);
    bench::sweep_options opt;
    opt.timeout = 20;
    opt.memory_mb = 512;
    opt.modes = {mode::first};
    const auto records = bench::sweep("legged", configs, instances, opt);
    REQUIRE(records.size() == 2);
    CHECK(records[0].status == bench::run_status::memory_out);
    CHECK(records[0].stopped());
    CHECK(records[1].status == bench::run_status::ok);
    CHECK(records[1].stats.plans == 1);
}

TEST_CASE("runs go in parallel with --jobs and come back in sweep order") {
    const auto configs = bench::configurations<legged::domain>(hana::tuple_t<filt, pre_int>);
    const auto instances = bench::load_instances(tiny_legged(), legged::load_instance);
    bench::sweep_options one, two;
    two.jobs = 2;
    const auto a = bench::sweep("legged", configs, instances, one), b = bench::sweep("legged", configs, instances, two);
    REQUIRE(a.size() == b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
        CHECK(b[k].run == k);
        CHECK(a[k].stats.plans == b[k].stats.plans);
        CHECK(a[k].stats.infeasible_all == b[k].stats.infeasible_all);
    }
}

TEST_CASE("bad requests are refused with a message") {
    const auto configs = bench::configurations<legged::domain>(hana::tuple_t<filt>);
    CHECK_THROWS_WITH(bench::select(configs, {"INT"}),
                      Catch::Contains("no configuration 'INT'") && Catch::Contains("FILT"));
    bench::sweep_options opt;
    opt.shard_index = 2;
    opt.shard_count = 2;
    CHECK_THROWS_AS(bench::plan_runs(1, 1, opt), usage_error);
    CHECK_THROWS_AS(bench::configurations<legged::domain>(hana::tuple_t<filt, bench::labelled<"FILT", pre_int>>),
                    usage_error);
    CHECK_THROWS_WITH(bench::record_from_json("{\"run\": 1}", "x.jsonl:3"),
                      Catch::Contains("x.jsonl:3") && Catch::Contains("instance"));
}

} // namespace sweep_test
