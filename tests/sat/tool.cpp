// The hybrid-sat tool: exit codes and output on a SAT, an UNSAT and a malformed file.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

// A namespace per file: the folder's tests build as one unit.
namespace tool_test {
namespace {
struct run_result {
    int exit_code;
    std::string out, err;
};

run_result run(const std::string& arguments) {
    const auto dir = std::filesystem::temp_directory_path();
    const auto out = dir / "hybrid-sat-test.out", err = dir / "hybrid-sat-test.err";
    const std::string command =
        std::string(HYBRID_SAT_TOOL) + " " + arguments + " >" + out.string() + " 2>" + err.string();
    const int status = std::system(command.c_str());
    auto slurp = [](const std::filesystem::path& p) {
        std::ifstream in(p);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    };
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

std::string cnf_file(const std::string& name) { return std::string(HYBRID_REFERENCE_DIR) + "/cnf/" + name; }

std::string write_temp(const std::string& name, const std::string& text) {
    const auto p = std::filesystem::temp_directory_path() / name;
    std::ofstream(p) << text;
    return p.string();
}
} // namespace

TEST_CASE("hybrid-sat on a satisfiable file", "[sat][tool]") {
    const run_result r = run(cnf_file("rand3-100-1.cnf"));
    CHECK(r.exit_code == 10);
    CHECK(r.out.find("\ns SATISFIABLE\n") != std::string::npos);
    CHECK(r.out.find("\nv ") != std::string::npos);
    CHECK(r.out.find(" 0\n") != std::string::npos);
    std::istringstream lines(r.out);
    for (std::string line; std::getline(lines, line);) {
        CHECK(line.size() <= 82);
        CHECK((line[0] == 'c' || line[0] == 's' || line[0] == 'v'));
    }
}

TEST_CASE("hybrid-sat on an unsatisfiable file", "[sat][tool]") {
    const run_result r = run(cnf_file("php-7-6.cnf") + " --luby");
    CHECK(r.exit_code == 20);
    CHECK(r.out.find("s UNSATISFIABLE\n") != std::string::npos);
    CHECK(r.out.find("\nv ") == std::string::npos);
}

TEST_CASE("hybrid-sat rejects malformed input and unknown options", "[sat][tool]") {
    const std::string bad = write_temp("hybrid-sat-bad.cnf", "p cnf 3 2\n1 2 0\n4 0\n");
    const run_result r = run(bad);
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("hybrid-sat-bad.cnf:3: literal 4 exceeds the 3 declared variables") != std::string::npos);
    CHECK(run(cnf_file("php-6-5.cnf") + " --frobnicate").exit_code == 1);
    CHECK(run("/nonexistent.cnf").exit_code == 1);
    CHECK(run(cnf_file("php-6-5.cnf") + " --timeout abc").exit_code == 1);
}

TEST_CASE("hybrid-sat --enumerate counts models", "[sat][tool]") {
    const std::string f = write_temp("hybrid-sat-three.cnf", "p cnf 3 1\n1 2 3 0\n");
    const run_result all = run(f + " --enumerate 0");
    CHECK(all.exit_code == 10);
    CHECK(all.out.find("c models 7\n") != std::string::npos);
    const run_result some = run(f + " --enumerate 2 --timeout 10");
    CHECK(some.out.find("c models 2\n") != std::string::npos);
    const run_result none = run(cnf_file("php-6-5.cnf") + " --enumerate 0");
    CHECK(none.exit_code == 20);
    CHECK(none.out.find("c models 0\n") != std::string::npos);
}

TEST_CASE("hybrid-sat shares the tools' command line: --help, --version, named mistakes", "[sat][tool]") {
    const run_result help = run("--help");
    CHECK(help.exit_code == 0);
    for (const char* word : {"FILE.cnf", "--enumerate", "--luby", "--timeout", "--version"})
        CHECK(help.out.find(word) != std::string::npos);
    const run_result version = run("--version");
    CHECK(version.exit_code == 0);
    CHECK(version.out.starts_with("hybrid-sat "));
    const run_result missing = run(cnf_file("php-6-5.cnf") + " --timeout");
    CHECK(missing.exit_code == 1);
    CHECK(missing.err.find("hybrid-sat: --timeout needs a value") != std::string::npos);
    const run_result two = run(cnf_file("php-6-5.cnf") + " " + cnf_file("php-6-5.cnf"));
    CHECK(two.exit_code == 1);
    CHECK(two.err.find("more than one input file") != std::string::npos);
}

} // namespace tool_test
