#!/usr/bin/env bash
# Builds the tool of the main job and runs it; the exit status is the tool's
# (hybrid-plan: 0 the run completed, 1 bad input, 3 the time limit stopped it).
#   BUILD_DIR   build tree (default: build, relative to the repository)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

# The main job: a tool from tools/ (built into $BUILD_DIR/tools/) and its arguments,
# relative to the repository root.
main_tool=hybrid-plan
main_args=(--instance examples/legged/instances/ll-01.json --strategy leg=pre,bal=int --mode first --print-plans)

build_dir=${BUILD_DIR:-build}
BUILD_DIR=$build_dir scripts/configure.sh >&2
targets=$(cmake --build "$build_dir" --target help)
if ! grep -qE "(^|[ .])$main_tool(:|\$)" <<<"$targets"; then
  echo "run.sh: the build has no target '$main_tool' (tools/ does not define it yet)" >&2
  exit 1
fi
cmake --build "$build_dir" -j"$(nproc)" --target "$main_tool" >&2
binary=$build_dir/tools/$main_tool
if [[ ! -x $binary ]]; then
  echo "run.sh: target '$main_tool' built, but $binary is not there" >&2
  exit 1
fi
exec "$binary" "${main_args[@]}"
