#pragma once
// The library's exceptions. Every message names where the problem is (a file and
// line, a field, a check and its input) and what is wrong with it.
#include <stdexcept>
#include <string>

namespace hybrid {

/// Malformed user input: a DIMACS file, an instance file, a strategy string.
struct input_error : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// A user-supplied low-level check failed to give an answer (it threw, or gave
/// two different answers for one input).
struct check_error : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// A request the library refuses by design (e.g. Pre on an input space too large).
struct usage_error : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// The time limit (solve_options::timeout) ran out where the run cannot hand back
/// partial results (e.g. during Pre's precomputation). Not a usage error.
struct time_limit_error : std::runtime_error {
    using std::runtime_error::runtime_error;
};

} // namespace hybrid
