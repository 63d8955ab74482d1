#pragma once
// What the fuzz targets report: a finding aborts, so that libFuzzer keeps the input
// and the replay test (replay.cpp) fails on it.
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace fuzz {

[[noreturn]] inline void finding(const char* what) {
    std::fprintf(stderr, "finding: %s\n", what);
    std::abort();
}

/// An error message must say where the problem is: it starts with the input's name.
inline void require_located(std::string_view message, std::string_view prefix) {
    if (!message.starts_with(prefix)) {
        std::fprintf(stderr, "message: %.*s\n", static_cast<int>(message.size()), message.data());
        finding("an input_error that does not name the input");
    }
}

} // namespace fuzz
