// hybrid-plan --dimacs: MiniSat on the written CNF agrees with the planner
// (satisfiable exactly when a plan exists with the checks Pre constrains and
// no others).
#include <catch2/catch.hpp>

#include <filesystem>
#include <set>

#include <nlohmann/json.hpp>

#include "run_tool.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace hybrid_plan_dimacs_test {
using namespace tool_test;

namespace {

/// MiniSat's verdict on a CNF file: 10 satisfiable, 20 unsatisfiable.
int minisat(const std::string& cnf) {
    const std::string command = std::string(HYBRID_MINISAT) + " -verb=0 " + cnf + " >/dev/null 2>&1";
    return exit_code_of(std::system(command.c_str()));
}

} // namespace

TEST_CASE("hybrid-plan --dimacs writes the CNF at the makespan, Pre's constraints included", "[tools][hybrid-plan]") {
    std::string ll01 = slurp(instance_file("legged/ll-01.json"));
    ll01.replace(ll01.find("\"horizon\": 5"), 12, "\"horizon\": 2");
    const std::string ll01_h2 = write_temp("dimacs-ll-01-h2.json", ll01);
    struct run_case {
        std::string instance, spec;
    };
    const run_case cases[] = {
        {reference_file("tiny/tl-01.json"), "all=none"},
        {reference_file("tiny/tl-01.json"), "leg=pre"},
        {instance_file("legged/ll-01.json"), "leg=pre"},
        {ll01_h2, "all=none"}, // a candidate exists at makespan 2 ...
        {ll01_h2, "leg=pre"},  // ... but none passes L_leg: Pre's clauses are in the CNF
        {instance_file("manipulation/rm-01.json"), "all=pre"},
        {reference_file("tiny/tm-02.json"), "rob=pre"},
    };
    std::set<int> verdicts;
    for (const auto& [instance, spec] : cases) {
        INFO(instance << " " << spec);
        const std::string cnf = temp_path("out.cnf").string();
        std::filesystem::remove(cnf);
        const run_result r = run("--instance " + instance + " --strategy " + spec + " --mode first --dimacs " + cnf);
        REQUIRE(r.exit_code == 0);
        CHECK(!std::filesystem::exists(cnf + ".tmp"));
        REQUIRE(std::filesystem::exists(cnf));
        CHECK(slurp(cnf).starts_with("p cnf "));
        const int verdict = minisat(cnf);
        const bool has_plan = nlohmann::json::parse(r.out).at("plans") > 0;
        CHECK(verdict == (has_plan ? 10 : 20));
        verdicts.insert(verdict);
    }
    CHECK(verdicts == std::set<int>{10, 20}); // both answers were put to the test
}

} // namespace hybrid_plan_dimacs_test
