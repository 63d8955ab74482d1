#!/bin/sh
# The state-space search beside the SAT search on every public instance, one
# process per configuration, both searches in the same run (bench/states/states_bench.cpp):
#   bench/states/run.sh [INSTANCES_DIR] [TIMEOUT]
# (INSTANCES_DIR holds legged/ and manipulation/; default: the shipped examples/)
# Columns: instance spec mode sat_s states_s ratio sat_plans states_plans states
# largest_layer edges search_mb (the state search's tables) peak_mb (the process
# so far, both searches); the last line per configuration is the geometric
# mean of the ratios. A MISMATCH line (plans differ) makes the exit status 1.
set -e
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
instances=${1:-$root/examples}
timeout=${2:-120}
out=${TMPDIR:-/tmp}/hybrid-states-bench
${CXX:-c++} -std=c++20 -O2 -DNDEBUG -I"$root/include" -I"$root/examples" -I/usr/include/eigen3 \
    "$here/states_bench.cpp" -o "$out"
if [ -d "$instances/legged/instances" ]; then sub=instances; else sub=.; fi
legged=$(ls "$instances"/legged/$sub/*.json)
manipulation=$(ls "$instances"/manipulation/$sub/*.json)
status=0
run() {  # mode spec files...
    mode=$1 spec=$2
    shift 2
    "$out" "$timeout" "$mode" "$spec" "$@" | tee "$out.txt" || status=1
    awk '$6 > 0 { s += log($6); n++ } END { if (n) printf "geomean %s %s ratio %.1f over %d instances\n", spec, mode, exp(s / n), n }' \
        spec="$spec" mode="$mode" "$out.txt"
}
echo "instance spec               mode      sat_s  states_s    ratio sat_pl st_pl    states  largest      edges search_mb peak_mb"
run all all=int $legged
run all leg=pre,bal=int $legged
run all all=int $manipulation
run all all=pre $manipulation
run first all=int $legged
run first leg=pre,bal=int $legged
run first all=int $manipulation
run first all=pre $manipulation
exit $status
