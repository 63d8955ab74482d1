// hybrid_tools/cli: the command-line syntax the tools share, and the one place
// that turns a failure into its message and exit code.
#include <catch2/catch.hpp>

#include <iostream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <hybrid_tools/cli/command_line.hpp>
#include <hybrid_tools/cli/errors.hpp>

// A namespace per file: the folder's tests build as one unit.
namespace cli_test {
using namespace hybrid::cli;

namespace {

struct parsed {
    std::string instance, timeout;
    bool print = false;
    std::vector<std::string> files;
};

/// Parses `args` with a small command line; returns the message of the error, or "".
std::string parse(std::vector<const char*> args, parsed& p, std::string* out = nullptr) {
    command_line cl("tool", "tool [options] FILE...", "A tool.");
    cl.value("--instance", p.instance, "FILE", "an instance");
    cl.value("--timeout", p.timeout, "S", "seconds");
    cl.flag("--print", p.print, "print");
    cl.operands("FILE", p.files, "files");
    args.insert(args.begin(), "tool");
    std::ostringstream captured;
    auto* old = std::cout.rdbuf(captured.rdbuf());
    std::string error;
    try {
        cl.parse(static_cast<int>(args.size()), args.data());
    } catch (const command_line_error& e) {
        error = e.what();
    } catch (const finished& f) {
        error = "finished " + std::to_string(f.code);
    }
    std::cout.rdbuf(old);
    if (out) *out = captured.str();
    return error;
}

int exit_code_of(const std::function<int()>& body, std::string& err) {
    std::ostringstream captured;
    auto* old = std::cerr.rdbuf(captured.rdbuf());
    const int code = run_tool("tool", body);
    std::cerr.rdbuf(old);
    err = captured.str();
    return code;
}

} // namespace

TEST_CASE("the shared command line takes values, flags and operands", "[tools][cli]") {
    parsed p;
    CHECK(parse({"--instance", "a.json", "--timeout=2.5", "--print", "x", "y"}, p).empty());
    CHECK(p.instance == "a.json");
    CHECK(p.timeout == "2.5");
    CHECK(p.print);
    CHECK(p.files == std::vector<std::string>{"x", "y"});
    parsed q;
    CHECK(parse({"--timeout", "-1"}, q).empty()); // a negative number is a value, refused later by the tool
    CHECK(q.timeout == "-1");
}

TEST_CASE("the shared command line names the flag of each mistake", "[tools][cli]") {
    parsed p;
    CHECK(parse({"--instance"}, p) == "--instance needs a value");
    CHECK(parse({"--instance", "a", "--instance", "b"}, p) == "--instance is given twice");
    CHECK(parse({"--print", "--print"}, p) == "--print is given twice");
    CHECK(parse({"--frobnicate"}, p) == "unknown option '--frobnicate'");
    std::string out;
    CHECK(parse({"--help"}, p, &out) == "finished 0");
    for (const char* word :
         {"usage: tool [options] FILE...", "--instance", "FILE", "--timeout", "--print", "--version"})
        CHECK(out.find(word) != std::string::npos);
    CHECK(parse({"--version"}, p, &out) == "finished 0");
    CHECK(std::regex_match(out, std::regex("tool [0-9]+\\.[0-9]+\\.[0-9]+\n")));
}

TEST_CASE("number<T> converts all of the text or names the flag", "[tools][cli]") {
    CHECK(number<int>("--n", "12", "an integer") == 12);
    CHECK(number<double>("--s", "0.25", "seconds") == 0.25);
    auto message = [](auto f) {
        try {
            f();
        } catch (const command_line_error& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    CHECK(message([] { number<int>("--n", "12x", "an integer"); }) == "--n expects an integer, not '12x'");
    CHECK(message([] { number<unsigned>("--n", "-5", "a count"); }) == "--n expects a count, not '-5'");
    CHECK(message([] { number<double>("--s", "nan", "seconds"); }) == "--s expects seconds, not 'nan'");
    CHECK(message([] { number<double>("--s", "", "seconds"); }) == "--s expects seconds, not ''");
    CHECK(split_list("a,,b,") == std::vector<std::string>{"a", "b"});
}

TEST_CASE("each kind of failure has one exit code and one message", "[tools][cli]") {
    std::string err;
    CHECK(exit_code_of([] { return 7; }, err) == 7);
    CHECK(err.empty());
    CHECK(exit_code_of([]() -> int { throw command_line_error("--x needs a value"); }, err) == exit_bad_input);
    CHECK(err == "tool: --x needs a value\n(tool --help lists the options)\n");
    CHECK(exit_code_of([]() -> int { throw hybrid::input_error("f.json: width: expected a number"); }, err) ==
          exit_bad_input);
    CHECK(err == "tool: f.json: width: expected a number\n");
    CHECK(exit_code_of([]() -> int { throw hybrid::usage_error("Pre on check 'bal': too large"); }, err) ==
          exit_bad_input);
    CHECK(exit_code_of([]() -> int { throw hybrid::check_error("check 'x' threw"); }, err) == exit_bad_input);
    CHECK(exit_code_of([]() -> int { throw hybrid::time_limit_error("the time limit ran out"); }, err) ==
          exit_timed_out);
    CHECK(err == "tool: the time limit ran out\n");
    CHECK(exit_code_of([]() -> int { throw std::bad_alloc(); }, err) == exit_memory_out);
    CHECK(exit_code_of([]() -> int { throw std::logic_error("an invariant"); }, err) == exit_internal);
    CHECK(err == "tool: internal error: an invariant\n");
    CHECK(exit_code_of([]() -> int { throw std::system_error(EAGAIN, std::generic_category(), "fork"); }, err) ==
          exit_internal);
    CHECK(exit_code_of([]() -> int { throw finished{0}; }, err) == 0);
    CHECK(err.empty());
}

} // namespace cli_test
