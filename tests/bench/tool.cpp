// hybrid-bench: the outputs of shards, merged, equal those of one unsharded run.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

// A namespace per file: the folder's tests build as one unit.
namespace tool_test {
namespace {

const std::string tool = std::string(HYBRID_BINARY_DIR) + "/tools/hybrid-bench";
const std::string tiny = std::string(HYBRID_REFERENCE_DIR) + "/tiny/";

std::string scratch(const std::string& name) {
    auto dir = std::filesystem::temp_directory_path() / ("hybrid-bench-tool-" + std::to_string(::getpid())) / name;
    std::filesystem::remove_all(dir);
    return dir.string();
}

int run(const std::string& args) { return std::system((tool + " " + args + " 2>/dev/null").c_str()); }

/// The fields of each run that do not depend on timing, in file order.
std::vector<nlohmann::json> runs(const std::string& dir) {
    std::ifstream in(dir + "/runs.jsonl");
    std::vector<nlohmann::json> out;
    for (std::string line; std::getline(in, line);) {
        auto j = nlohmann::json::parse(line);
        nlohmann::json k;
        for (auto key : {"run", "instance", "config", "strategy", "mode", "status", "plans", "infeasible_first",
                         "infeasible_all", "ll_count", "horizon"})
            k[key] = j[key];
        out.push_back(k);
    }
    return out;
}

} // namespace

TEST_CASE("shards merged give the runs of the whole sweep") {
    const std::string common = "--instances " + tiny + "tl-01.json --instances " + tiny + "tl-02.json --instances " +
                               tiny + "tl-03.json --domain legged --configs FILT,PRE+INT,REPL --timeout 30 ";
    const auto whole = scratch("whole"), s0 = scratch("s0"), s1 = scratch("s1"), s2 = scratch("s2"),
               merged = scratch("merged");
    REQUIRE(run(common + "--out " + whole) == 0);
    REQUIRE(run(common + "--shard 0/3 --out " + s0) == 0);
    REQUIRE(run(common + "--shard 1/3 --out " + s1) == 0);
    REQUIRE(run(common + "--shard 2/3 --out " + s2) == 0);
    CHECK(runs(s1).size() == 6);
    REQUIRE(run("merge --out " + merged + " " + s2 + " " + s0 + " " + s1) == 0);
    const auto a = runs(whole), b = runs(merged);
    REQUIRE(a.size() == 3 * 3 * 2);
    CHECK(a == b);
    CHECK(WEXITSTATUS(run("merge --out " + merged + "-twice " + s0 + " " + s0)) == 1);   // a run twice
    CHECK(WEXITSTATUS(run("merge --out " + merged + "-missing " + s0 + " " + s2)) == 1); // shard 1 missing
    CHECK(!std::filesystem::exists(merged + "-missing/runs.jsonl"));
    REQUIRE(run("merge --partial --out " + merged + "-partial " + s0 + " " + s2) == 0);
    CHECK(runs(merged + "-partial").size() == 12);
    const auto other = scratch("other"); // the same instances and shard, another limit: another sweep
    REQUIRE(run(common + "--max-plans 3 --shard 1/3 --out " + other) == 0);
    CHECK(WEXITSTATUS(run("merge --out " + merged + "-mixed " + s0 + " " + other + " " + s2)) == 1);
    CHECK(WEXITSTATUS(run("merge --partial --out " + merged + "-mixed " + s0 + " " + other + " " + s2)) == 1);
    REQUIRE(run(common + "--shard 1/3 --dry-run > " + other + "/plan.json") == 0); // the identity without running
    std::ifstream plan(other + "/plan.json");
    const auto identity = nlohmann::json::parse(plan);
    std::ifstream manifest(s1 + "/shard.json");
    CHECK(identity["sweep"] == nlohmann::json::parse(manifest)["sweep"]);
    CHECK(identity["runs"] == 18);
    CHECK(identity["shard_runs"] == 6);
    std::ifstream t(merged + "/tables.md");
    std::string tables((std::istreambuf_iterator<char>(t)), {});
    CHECK(tables.find("| PRE+INT |") != std::string::npos);
    CHECK(tables.find("3 instances") != std::string::npos);
    std::filesystem::remove_all(std::filesystem::path(whole).parent_path());
}

TEST_CASE("hybrid-bench refuses bad input with exit code 1") {
    const auto out = scratch("bad");
    CHECK(WEXITSTATUS(run("--instances " + tiny + "tl-01.json --domain legged --configs NOPE --out " + out)) == 1);
    CHECK(WEXITSTATUS(run("--instances " + tiny + "tl-01.json --domain walking --out " + out)) == 1);
    CHECK(WEXITSTATUS(run("--instances " + tiny + "tl-01.json --domain legged --shard 3/3 --out " + out)) == 1);
    CHECK(WEXITSTATUS(run("--instances " + tiny + "tm-01.json --domain legged --out " + out)) == 1);
    CHECK(WEXITSTATUS(run("merge --out " + out + " /nonexistent")) == 1);
    CHECK(!std::filesystem::exists(out + "/runs.jsonl"));
}

TEST_CASE("hybrid-bench shares the tools' command line: --help, --version, named mistakes") {
    const auto dir = scratch("cli");
    std::filesystem::create_directories(dir);
    auto output = [&](const std::string& args, const std::string& file) {
        const int status = std::system((tool + " " + args + " >" + dir + "/" + file + " 2>&1").c_str());
        std::ifstream in(dir + "/" + file);
        return std::pair(WEXITSTATUS(status), std::string((std::istreambuf_iterator<char>(in)), {}));
    };
    const auto [help_code, help] = output("--help", "help");
    CHECK(help_code == 0);
    for (const char* word : {"--instances", "--domain", "--configs", "--timeout", "--max-plans", "--memory-limit",
                             "--jobs", "--shard", "--dry-run", "--out", "merge", "PRE+INT"})
        CHECK(help.find(word) != std::string::npos);
    const auto [version_code, version] = output("--version", "version");
    CHECK(version_code == 0);
    CHECK(version.starts_with("hybrid-bench "));
    const auto [twice_code, twice] =
        output("--domain legged --domain legged --instances " + tiny + "tl-01.json --out x", "twice");
    CHECK(twice_code == 1);
    CHECK(twice.find("hybrid-bench: --domain is given twice") != std::string::npos);
    const auto [jobs_code, jobs] =
        output("--domain legged --instances " + tiny + "tl-01.json --jobs many --out x", "jobs");
    CHECK(jobs_code == 1);
    CHECK(jobs.find("--jobs expects a positive integer, not 'many'") != std::string::npos);
    std::filesystem::remove_all(dir);
}

} // namespace tool_test
