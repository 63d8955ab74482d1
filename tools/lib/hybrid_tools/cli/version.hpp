#pragma once
// The version the tools print for --version: the library's (hybrid/version.hpp,
// generated from CMake's project(VERSION)).
#include <string>

#include <hybrid/version.hpp>

namespace hybrid::cli {

inline std::string version_string() { return std::string(hybrid::version); }

} // namespace hybrid::cli
