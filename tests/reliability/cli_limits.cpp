// The limits of hybrid-plan, end to end: --timeout holds within 5 % in the search, in
// Pre's precomputation, in a batch precomputation and in the lowering of a large
// instance (the watchdog of tools/lib/hybrid_tools/cli/run_guard.hpp); SIGINT gives the
// statistics and exit 130; --memory-limit gives partial statistics and exit 4;
// --max-plans N gives exactly N plans; a failing --dimacs run leaves no file.
#include <catch2/catch.hpp>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include "support/data.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace cli_limits_test {
namespace {

using test_support::instance_file;
using test_support::reference_file;

struct outcome {
    int exit_code;
    nlohmann::json report;
    double wall;
};

std::string temp(const std::string& name) {
    return (std::filesystem::temp_directory_path() / ("hybrid-reliability-" + std::to_string(::getpid()) + "-" + name))
        .string();
}

/// Runs hybrid-plan with `arguments`; with `interrupt_after` > 0, sends SIGINT then.
outcome run(const std::string& arguments, double interrupt_after = 0) {
    const std::string out = temp("stdout.json");
    const std::string command =
        std::string("exec ") + HYBRID_PLAN_TOOL + " " + arguments + " > " + out + " 2>/dev/null";
    const auto t0 = std::chrono::steady_clock::now();
    const pid_t pid = fork();
    if (pid == 0) {
        execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    if (interrupt_after > 0) {
        usleep(static_cast<useconds_t>(interrupt_after * 1e6));
        kill(pid, SIGINT);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::ifstream in(out);
    nlohmann::json report = nlohmann::json::parse(in, nullptr, false);
    std::filesystem::remove(out);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, report, wall};
}

/// A copy of a shipped instance file with a larger grid (slow to lower and to precompute).
std::string enlarged(const std::string& file, int side) {
    std::ifstream in(instance_file(file));
    auto j = nlohmann::json::parse(in);
    j["width"] = side;
    j["height"] = side;
    const std::string path = temp(std::to_string(side) + "-" + std::filesystem::path(file).filename().string());
    std::ofstream(path) << j.dump();
    return path;
}

} // namespace

TEST_CASE("hybrid-plan: --timeout holds within 5 % wherever the run is", "[reliability][limits][cli]") {
    const std::string big_legged = enlarged("legged/ll-01.json", 60),
                      big_manipulation = enlarged("manipulation/rm-01.json", 60);
    struct where {
        const char* what;
        std::string arguments;
        double timeout; // well inside the run's work on a fast machine
    };
    for (const auto& w :
         {where{"search (FILT enumeration)",
                "--instance " + instance_file("legged/ll-03.json") + " --strategy all=filt --mode all", 2},
          // The whole run takes about 1.4 s on a fast machine: Pre's 13 M inputs, then the encoding.
          where{"lowering and Pre's precomputation", "--instance " + big_legged + " --strategy leg=pre --mode first",
                0.8},
          // L_rob's batch takes about 0.15 s; the limit falls in the encoding after it.
          where{"batch precomputation, then the encoding",
                "--instance " + big_manipulation + " --strategy rob=pre --mode first", 1}}) {
        INFO(w.what);
        const double timeout = w.timeout;
        const auto r = run(w.arguments + " --timeout " + std::to_string(timeout));
        CHECK(r.exit_code == 3);
        REQUIRE(r.report.is_object());
        CHECK(r.report["timed_out"] == true);
        CHECK(r.report["time_all"].get<double>() <= 1.05 * timeout);
        CHECK(r.wall <= 1.05 * timeout + 0.1); // the process start and exit included
        WARN(w.what << ": stopped at " << r.report["time_all"].get<double>() << " s for --timeout " << timeout);
    }
    std::filesystem::remove(big_legged);
    std::filesystem::remove(big_manipulation);
}

TEST_CASE("hybrid-plan: SIGINT prints the statistics and exits with 130", "[reliability][limits][cli]") {
    const std::string big_legged = enlarged("legged/ll-01.json", 60);
    for (const std::string& arguments :
         {"--instance " + instance_file("legged/ll-03.json") + " --strategy all=filt --mode all",
          "--instance " + big_legged + " --strategy leg=pre --mode first"}) {
        INFO(arguments);
        const auto r = run(arguments, 1.0);
        CHECK(r.exit_code == 130);
        REQUIRE(r.report.is_object());
        CHECK(r.report["interrupted"] == true);
        CHECK(r.report["timed_out"] == false);
        CHECK(r.wall < 1.0 + 0.6); // the library stops, or the watchdog after 0.5 s
    }
    std::filesystem::remove(big_legged);
}

TEST_CASE("hybrid-plan: --memory-limit stops cleanly with partial statistics", "[reliability][limits][cli]") {
    // A 60x60 legged grid with Pre on the legs passes 250 MB within 5 s.
    const std::string big = enlarged("legged/ll-01.json", 60);
    const auto r = run("--instance " + big + " --strategy leg=pre --mode first --memory-limit 100");
    CHECK(r.exit_code == 4);
    REQUIRE(r.report.is_object());
    CHECK(r.report["memory_out"] == true);
    CHECK(r.report["partial"] == true);
    CHECK(r.report["instance"] == "ll-01");
    std::filesystem::remove(big);
}

TEST_CASE("hybrid-plan: --max-plans N gives exactly N plans when more exist", "[reliability][limits][cli]") {
    // tm-01 has 94 feasible plans (tests/data/reference/tiny/expected.json).
    for (int cap : {1, 2, 17, 93}) {
        for (const char* spec : {"all=int", "all=filt", "all=repl", "leg=pre,bal=int"}) {
            if (std::string(spec).starts_with("leg")) continue; // a legged spec: not for this instance
            const auto r = run("--instance " + reference_file("tiny/tm-01.json") + " --strategy " + spec +
                               " --mode all --print-plans --max-plans " + std::to_string(cap));
            INFO(spec << " --max-plans " << cap);
            CHECK(r.exit_code == 0);
            CHECK(r.report["plans"] == cap);
            CHECK(r.report["plan_list"].size() == static_cast<std::size_t>(cap));
        }
    }
    const auto all =
        run("--instance " + reference_file("tiny/tm-01.json") + " --strategy all=int --mode all --max-plans 1000");
    CHECK(all.report["plans"] == 94);
}

TEST_CASE("hybrid-plan: a failing run leaves no partial --dimacs or --render file", "[reliability][faults][cli]") {
    const std::string cnf = temp("out.cnf"), page = temp("out.html");
    // Pre refused (input space above the limit): the run fails before anything is written.
    const auto refused = run("--instance " + instance_file("legged/ll-01.json") +
                             " --strategy all=pre --mode first --dimacs " + cnf + " --render " + page);
    CHECK(refused.exit_code == 1);
    CHECK_FALSE(std::filesystem::exists(cnf));
    CHECK_FALSE(std::filesystem::exists(cnf + ".tmp"));
    CHECK_FALSE(std::filesystem::exists(page));
    // A directory that does not exist: an error naming the file, no temporary left.
    const std::string missing = temp("no-such-dir") + "/out.cnf";
    const auto unwritable =
        run("--instance " + reference_file("tiny/tl-01.json") + " --strategy all=int --mode first --dimacs " + missing);
    CHECK(unwritable.exit_code == 1);
    CHECK_FALSE(std::filesystem::exists(missing + ".tmp"));
    // Stopped by the watchdog while the big instance is lowered: no CNF either.
    const std::string big = enlarged("legged/ll-01.json", 60);
    const auto stopped = run("--instance " + big + " --strategy leg=pre --mode first --timeout 1 --dimacs " + cnf);
    CHECK(stopped.exit_code == 3);
    CHECK_FALSE(std::filesystem::exists(cnf));
    std::filesystem::remove(big);
    std::filesystem::remove(cnf + ".tmp");
}

} // namespace cli_limits_test
