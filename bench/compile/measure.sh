#!/bin/sh
# Compile-time cost of the specialised planners: builds one translation unit
# per line of planners.txt (each a tiny program that loads an instance and
# solves it with that planner), one after the other, and prints a Markdown
# table of build time (compile + link, wall seconds) and binary size; the
# first row is a unit that includes only <hybrid/plan.hpp>. Rows are named
# DOMAIN LABEL; planners.txt gives the planner type of each.
#
#   bench/compile/measure.sh [PLANNER_LIST]      (CXX and CXXFLAGS are honoured)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
list=${1:-$here/planners.txt}
cxx=${CXX:-g++}
flags=${CXXFLAGS:--std=c++20 -O2 -DNDEBUG}
includes="-I$root/include -I$root/examples -I/usr/include/eigen3"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

now() { date +%s.%N; }

# measure NAME SOURCE: one row of the table.
measure() {
    start=$(now)
    # shellcheck disable=SC2086
    $cxx $flags $includes -o "$work/$1" "$2"
    end=$(now)
    size=$(stat -c %s "$work/$1")
    text=$(size -A "$work/$1" | awk '$1 == ".text" { print $2 }')
    printf '| %s | %.1f | %d | %d |\n' "$3" "$(echo "$end - $start" | bc)" $((size / 1024)) $((text / 1024))
}

echo "Compiler: $($cxx --version | head -n 1); flags: $flags"
echo
echo "| translation unit | build time (s) | binary (KiB) | .text (KiB) |"
echo "|---|---:|---:|---:|"

printf '#include <hybrid/plan.hpp>\nint main() { return 0; }\n' > "$work/plan_only.cpp"
measure plan_only "$work/plan_only.cpp" '`#include <hybrid/plan.hpp>` only'

n=0
grep -v '^#' "$list" | grep -v '^[[:space:]]*$' | while IFS='|' read -r domain label policies; do
    domain=$(echo "$domain" | tr -d '[:space:]')
    label=$(echo "$label" | tr -d '[:space:]')
    policies=$(echo "$policies" | sed 's/^[[:space:]]*//; s/[[:space:]]*$//')
    n=$((n + 1))
    cat > "$work/planner_$n.cpp" <<CPP
#include <hybrid/plan.hpp>
#include "$domain/domain.hpp"
#include "$domain/load.hpp"
int main(int argc, char** argv) {
    if (argc != 2) return 2;
    hybrid::planner<$domain::domain, $policies> p($domain::load_instance(argv[1]));
    return p.solve().stats.plans > 0 ? 0 : 1;
}
CPP
    measure "planner_$n" "$work/planner_$n.cpp" "$domain $label"
done
