#pragma once
// How the tools end: one exit code per kind of failure, and the one place that
// turns an exception into its message and exit code (report_failure).
//   bad input or usage  1  hybrid::input_error (command_line_error among them),
//                          hybrid::usage_error, hybrid::check_error
//   internal error      2  anything else: a bug or the system (fork, pipe, ...)
//   time limit          3  hybrid::time_limit_error
//   memory limit        4  std::bad_alloc
#include <exception>
#include <functional>
#include <iostream>
#include <new>
#include <string>
#include <string_view>

#include <hybrid/error.hpp>
#include <hybrid/detail/gcc_false_positives.hpp>

HYBRID_GCC_FALSE_POSITIVES_OFF
namespace hybrid::cli {

inline constexpr int exit_completed = 0;     ///< the run completed, with plans or without
inline constexpr int exit_bad_input = 1;     ///< bad input or usage (message on stderr)
inline constexpr int exit_internal = 2;      ///< an internal error (message on stderr)
inline constexpr int exit_timed_out = 3;     ///< the time limit stopped the run
inline constexpr int exit_memory_out = 4;    ///< the memory limit stopped the run
inline constexpr int exit_interrupted = 130; ///< SIGINT stopped the run, as shells count it

/// A bad command line: the message is followed by a pointer to --help.
struct command_line_error : input_error {
    using input_error::input_error;
};

/// Thrown once --help or --version has been printed: the tool ends with `code`.
struct finished {
    int code = exit_completed;
};

/// Prints what `failure` says on stderr, prefixed by the tool's name, and returns
/// its exit code. `out_of_memory`, when set, answers std::bad_alloc instead.
inline int report_failure(std::string_view tool, std::exception_ptr failure,
                          const std::function<int()>& out_of_memory = {}) {
    auto say = [&](const std::string& text) { std::cerr << tool << ": " << text << '\n'; };
    try {
        std::rethrow_exception(failure);
    } catch (const finished& f) {
        return f.code;
    } catch (const command_line_error& e) {
        say(e.what());
        std::cerr << '(' << tool << " --help lists the options)\n";
        return exit_bad_input;
    } catch (const time_limit_error& e) {
        say(e.what());
        return exit_timed_out;
    } catch (const input_error& e) {
        say(e.what());
        return exit_bad_input;
    } catch (const usage_error& e) {
        say(e.what());
        return exit_bad_input;
    } catch (const check_error& e) {
        say(e.what());
        return exit_bad_input;
    } catch (const std::bad_alloc&) {
        if (out_of_memory) return out_of_memory();
        say("out of memory");
        return exit_memory_out;
    } catch (const std::exception& e) {
        say(std::string("internal error: ") + e.what());
        return exit_internal;
    } catch (...) {
        say("internal error: an unknown exception");
        return exit_internal;
    }
}

/// Runs a tool's body: its return value is the exit code, and every failure is
/// reported by report_failure.
template <class Body> int run_tool(std::string_view tool, Body&& body, const std::function<int()>& out_of_memory = {}) {
    try {
        return body();
    } catch (...) {
        return report_failure(tool, std::current_exception(), out_of_memory);
    }
}

} // namespace hybrid::cli
HYBRID_GCC_FALSE_POSITIVES_ON
