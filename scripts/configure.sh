#!/usr/bin/env bash
# Installs missing dependencies and configures a build tree; shared by test.sh and run.sh
# so that both use the same tree with the same settings.
#   scripts/configure.sh [extra cmake options...]
#   BUILD_DIR   build tree (default: build)
# The defaults (Release, warnings as errors) come first, so extra options override them.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-build}

"$root/scripts/deps.sh"
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DHYBRID_WERROR=ON "$@"
