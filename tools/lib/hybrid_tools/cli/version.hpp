#pragma once
// The version the tools print for --version: the library's (hybrid/version.hpp,
// generated from CMake's project(VERSION)).
#include <string>

#include <hybrid/version.hpp>
#include <hybrid/detail/gcc_false_positives.hpp>

HYBRID_GCC_FALSE_POSITIVES_OFF
namespace hybrid::cli {

inline std::string version_string() { return std::string(hybrid::version); }

} // namespace hybrid::cli
HYBRID_GCC_FALSE_POSITIVES_ON
