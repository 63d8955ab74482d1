#pragma once
// Runs the built hybrid-plan binary (HYBRID_PLAN_TOOL) and collects its exit
// code, stdout and stderr; temporary files are named per process, so that
// the test executables can run in parallel.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include "support/data.hpp"

namespace tool_test {

struct run_result {
    int exit_code;
    std::string out, err;
};

inline std::filesystem::path temp_path(const std::string& name) {
    return std::filesystem::temp_directory_path() / ("hybrid-plan-test-" + std::to_string(::getpid()) + "-" + name);
}

inline std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

inline int exit_code_of(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }

inline run_result run(const std::string& arguments) {
    const auto out = temp_path("stdout"), err = temp_path("stderr");
    const std::string command =
        std::string(HYBRID_PLAN_TOOL) + " " + arguments + " >" + out.string() + " 2>" + err.string();
    const int status = std::system(command.c_str());
    return {exit_code_of(status), slurp(out), slurp(err)};
}

inline std::string write_temp(const std::string& name, const std::string& text) {
    const auto p = temp_path(name);
    std::ofstream(p) << text;
    return p.string();
}

using test_support::instance_file;
using test_support::reference_file;

} // namespace tool_test
