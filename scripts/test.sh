#!/usr/bin/env bash
# Builds hybrid and runs every test.
#   scripts/test.sh [extra cmake options...]
#   BUILD_DIR   build tree (default: build, relative to the repository)
#   CTEST_ARGS  extra ctest arguments, e.g. "-LE slow" or "-L packaging"
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
build_dir=${BUILD_DIR:-build}
jobs=$(nproc)

BUILD_DIR=$build_dir scripts/configure.sh "$@"
cmake --build "$build_dir" -j"$jobs"
# shellcheck disable=SC2086 # CTEST_ARGS is a list of words
ctest --test-dir "$build_dir" --output-on-failure -j"$jobs" ${CTEST_ARGS:-}
