// hybrid-plan on bad command lines and bad instance files: exit code 1 and a
// message that names the flag, the file or the field.
#include <catch2/catch.hpp>

#include "run_tool.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace hybrid_plan_errors_test {
using namespace tool_test;

namespace {

const std::string ll01 = instance_file("legged/ll-01.json");
const std::string plan_ll01 = "--instance " + ll01 + " --strategy all=int --mode first ";

/// The run fails with exit code 1, prints nothing on stdout, and its message contains `what`.
void check_refused(const std::string& arguments, const std::string& what) {
    INFO("hybrid-plan " << arguments);
    const run_result r = run(arguments);
    CHECK(r.exit_code == 1);
    CHECK(r.out.empty());
    INFO("stderr: " << r.err);
    CHECK(r.err.starts_with("hybrid-plan: "));
    CHECK(r.err.find(what) != std::string::npos);
}

} // namespace

TEST_CASE("hybrid-plan --help lists the flags and the strategy names", "[tools][hybrid-plan]") {
    const run_result r = run("--help");
    CHECK(r.exit_code == 0);
    for (const char* word :
         {"--instance", "--strategy", "--mode", "--max-plans", "--timeout", "--incremental", "--print-plans",
          "--dimacs", "--dump-check", "none", "pre", "int-la", "filt", "repl-inc", "repl-batch"})
        CHECK(r.out.find(word) != std::string::npos);
}

TEST_CASE("hybrid-plan --version prints the project's version", "[tools][hybrid-plan]") {
    const run_result r = run("--version");
    CHECK(r.exit_code == 0);
    CHECK(r.out.starts_with("hybrid-plan "));
    CHECK(r.out.find('.') != std::string::npos);
}

TEST_CASE("hybrid-plan refuses each flag's bad values, naming the flag", "[tools][hybrid-plan]") {
    check_refused("--instance", "--instance needs a value");
    check_refused("--strategy all=int --mode first", "--instance FILE is required");
    check_refused("--instance " + ll01 + " --mode first", "--strategy SPEC is required");
    check_refused("--instance " + ll01 + " --strategy all=int", "--mode first|all is required");

    check_refused("--instance " + ll01 + " --mode first --strategy", "--strategy needs a value");
    check_refused("--instance " + ll01 + " --mode first --strategy all=fast", "--strategy: unknown strategy 'fast'");
    check_refused("--instance " + ll01 + " --mode first --strategy arm=int",
                  "--strategy: the domain has no check 'arm'");
    check_refused("--instance " + ll01 + " --mode first --strategy leg", "--strategy: 'leg' is not CHECK=STRATEGY");
    check_refused("--instance " + ll01 + " --mode first --strategy leg=int,leg=pre", "given two strategies");

    check_refused("--instance " + ll01 + " --strategy all=int --mode", "--mode needs a value");
    check_refused("--instance " + ll01 + " --strategy all=int --mode some", "--mode expects first or all, not 'some'");

    check_refused(plan_ll01 + "--max-plans", "--max-plans needs a value");
    check_refused(plan_ll01 + "--max-plans ten", "--max-plans expects a positive integer, not 'ten'");
    check_refused(plan_ll01 + "--max-plans -5", "--max-plans expects a positive integer, not '-5'");
    check_refused(plan_ll01 + "--max-plans 0", "--max-plans expects a positive integer, not 0");
    check_refused(plan_ll01 + "--max-plans 12x", "--max-plans expects a positive integer, not '12x'");

    check_refused(plan_ll01 + "--timeout", "--timeout needs a value");
    check_refused(plan_ll01 + "--timeout soon", "--timeout expects a positive number of seconds, not 'soon'");
    check_refused(plan_ll01 + "--timeout -1", "--timeout expects a positive number of seconds, not '-1'");
    check_refused(plan_ll01 + "--timeout 0", "--timeout expects a positive number of seconds, not '0'");
    check_refused(plan_ll01 + "--timeout nan", "--timeout expects a positive number of seconds, not 'nan'");

    check_refused(plan_ll01 + "--incremental", "--incremental needs a value");
    check_refused(plan_ll01 + "--incremental 2.5",
                  "--incremental expects a makespan (a non-negative integer), not '2.5'");
    check_refused(plan_ll01 + "--incremental -2", "--incremental expects a makespan (a non-negative integer), not -2");

    check_refused(plan_ll01 + "--dimacs", "--dimacs needs a value");
    check_refused(plan_ll01 + "--dimacs /nonexistent-dir/out.cnf",
                  "--dimacs: cannot write '/nonexistent-dir/out.cnf.tmp'");

    check_refused("--instance " + ll01 + " --dump-check", "--dump-check needs a value");
    check_refused("--instance " + ll01 + " --dump-check arm",
                  "--dump-check: the domain has no check 'arm' (its checks: leg, bal)");
    check_refused("--instance " + ll01 + " --dump-check bal", "--dump-check: check 'bal' is not a two-cell check");
    check_refused("--instance " + instance_file("manipulation/rm-01.json") + " --dump-check leg",
                  "--dump-check: the domain has no check 'leg' (its checks: rob, pay)");

    check_refused(plan_ll01 + "--frobnicate", "unknown option '--frobnicate'");
    check_refused(plan_ll01 + "--print-plans yes", "unexpected argument 'yes'");
    check_refused(plan_ll01 + "--mode all", "--mode is given twice");
}

TEST_CASE("hybrid-plan passes on the library's refusal of Pre on L_bal", "[tools][hybrid-plan]") {
    check_refused("--instance " + ll01 + " --strategy leg=int,bal=pre --mode first", "Pre on check 'bal'");
}

TEST_CASE("hybrid-plan names the file and the field of a bad instance", "[tools][hybrid-plan]") {
    const std::string chess = write_temp("chess.json", R"({"domain": "chess", "width": 8})");
    check_refused("--instance " + chess + " --strategy all=int --mode first",
                  chess + ": domain: expected \"legged\" or \"manipulation\", got \"chess\"");
    const std::string no_domain = write_temp("no-domain.json", R"({"width": 8})");
    check_refused("--instance " + no_domain + " --strategy all=int --mode first", no_domain + ": domain: missing");
    const std::string list = write_temp("list.json", "[1, 2]");
    check_refused("--instance " + list + " --strategy all=int --mode first",
                  list + ": (top level): expected an object");

    // A legged file whose width is not a number: the strict loader's message.
    std::string text = slurp(ll01);
    text.replace(text.find("\"width\": 10"), 11, "\"width\": \"ten\"");
    const std::string bad_width = write_temp("bad-width.json", text);
    check_refused("--instance " + bad_width + " --strategy all=int --mode first", bad_width + ": width: ");

    const std::string truncated = write_temp("truncated.json", slurp(ll01).substr(0, 40));
    check_refused("--instance " + truncated + " --strategy all=int --mode first", truncated + ": invalid JSON");
    check_refused("--instance /nonexistent.json --strategy all=int --mode first",
                  "/nonexistent.json: cannot open file");
}

} // namespace hybrid_plan_errors_test
